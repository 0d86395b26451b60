# GUI tests: drive the real main window (run under Xvfb: scripts/test.sh wraps ctest in
# xvfb-run). The 3D view needs OpenGL, so these tests need a display, not the offscreen platform.
rotortwin_add_test(NAME WorkbenchGuiTest SOURCES WorkbenchGuiTest.cpp
  LIBS rotortwin_workbench LABELS gui TIMEOUT 600)
rotortwin_add_test(NAME WorkbenchUnitTest SOURCES WorkbenchUnitTest.cpp
  LIBS rotortwin_workbench LABELS gui)
set_tests_properties(WorkbenchUnitTest PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
include(faults.cmake)
