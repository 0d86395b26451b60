# Issue 11, item 4: the shipped fitted model opens with its measured run-up (Bode, polar), the
# base state's 1X orbits at both planes and live tuning against them (real campaign data).
# Needs a display (xvfb-run) and the active window (slider drag).
rotortwin_add_test(NAME MeasuredRunUpGuiTest SOURCES MeasuredRunUpGuiTest.cpp
  LIBS rotortwin_workbench LABELS gui data TIMEOUT 900)
set_tests_properties(MeasuredRunUpGuiTest PROPERTIES RESOURCE_LOCK x11_active_window)
