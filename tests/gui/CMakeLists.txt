# GUI tests: drive the real main window (run under Xvfb: scripts/test.sh wraps ctest in
# xvfb-run). The 3D view needs OpenGL, so these tests need a display, not the offscreen platform.
rotortwin_add_test(NAME WorkbenchGuiTest SOURCES WorkbenchGuiTest.cpp
  LIBS rotortwin_workbench LABELS gui TIMEOUT 600)
rotortwin_add_test(NAME ReportViewsGuiTest SOURCES ReportViewsGuiTest.cpp
  LIBS rotortwin_workbench LABELS gui TIMEOUT 600)
# Issue 9: the 3D shaft tab opened with the mouse (its picture rendered off the GUI thread).
rotortwin_add_test(NAME ShaftTabGuiTest SOURCES ShaftTabGuiTest.cpp
  LIBS rotortwin_workbench LABELS gui TIMEOUT 300)
rotortwin_add_test(NAME WorkbenchUnitTest SOURCES WorkbenchUnitTest.cpp
  LIBS rotortwin_workbench LABELS gui)
set_tests_properties(WorkbenchUnitTest PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
# Importing cut, rate-less and frequency-domain logs through the Import panel (real files).
rotortwin_add_test(NAME LogImportGuiTest SOURCES LogImportGuiTest.cpp
  LIBS rotortwin_workbench LABELS gui data TIMEOUT 300)
# Issue 9: a 140 MB CSV read on the Import panel's worker with progress and Cancel (written in
# the test's temporary folder).
rotortwin_add_test(NAME LogImportWorkerGuiTest SOURCES LogImportWorkerGuiTest.cpp
  LIBS rotortwin_workbench LABELS gui TIMEOUT 600)
include(faults.cmake)

# The first-paint guard starts its own Xvfb and openbox (a person's desktop, not xvfb-run's bare
# server) and the real rotortwin program on each shipped model.
# Each model's start waits for content as long as a loaded machine needs (the first paint is
# logged, not asserted as a time).
rotortwin_add_test(NAME FirstPaintGuardTest SOURCES FirstPaintGuardTest.cpp LABELS gui
  TIMEOUT 1200)
target_compile_definitions(FirstPaintGuardTest PRIVATE
  ROTORTWIN_GUI_BINARY="$<TARGET_FILE:rotortwin>")
add_dependencies(FirstPaintGuardTest rotortwin)
include(panels.cmake)
# Issue 9: the window in Norwegian as LANG=nb_NO.UTF-8 starts it; every tab, panel and dialog
# shown with the mouse, no text cut, message-box buttons in Norwegian. Needs a display.
rotortwin_add_test(NAME NorwegianScreensGuiTest SOURCES NorwegianScreensGuiTest.cpp
  LIBS rotortwin_workbench LABELS gui TIMEOUT 900)
include(recovery.cmake)
include(live.cmake)
include(measured.cmake)

# Every test that shows a window on the shared Xvfb (scripts/test.sh runs ctest -j inside one
# server) runs one at a time: the tests that need the active window (shortcuts go to it) lose
# it to any other window that appears, including the real program KillTest starts. Seen:
# LivePanelGuiTest's qWaitForWindowActive failed beside WorkbenchGuiTest; on a clean clone
# NorwegianScreensGuiTest (window not active, Balancing window not shown) and RecoveryGuiTest
# (no recovery file within its wait) failed beside KillTest and passed alone. The first-paint
# guard starts a server of its own and is not in the list.
set_tests_properties(WorkbenchGuiTest FaultsPanelTest BalancingPanelGuiTest PanelBehaviourGuiTest
                     RecoveryGuiTest LivePanelGuiTest NorwegianScreensGuiTest KillTest
                     FileJobsGuiTest ShaftTabGuiTest ReportViewsGuiTest LogImportGuiTest
                     LogImportWorkerGuiTest MeasuredRunUpGuiTest
                     LiveShaftViewTest LiveSoundInputTest RecoveryVersion1GuiTest
                     PROPERTIES RESOURCE_LOCK x11_active_window)
