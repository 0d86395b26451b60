# Never losing work (issues 9 and 13): autosave, recovery, redo keys and Escape in the window
# (RecoveryGuiTest), and the real program killed during save, autosave, export and a long run
# (KillTest, which starts build/app/gui/rotortwin with --test-control). Both need a display.
rotortwin_add_test(NAME RecoveryGuiTest SOURCES RecoveryGuiTest.cpp
  LIBS rotortwin_workbench LABELS gui TIMEOUT 1200)
# The window redraws its views after each step; on a loaded 2-core machine one test function
# can take longer than QtTest's 300 s default.
set_tests_properties(RecoveryGuiTest PROPERTIES ENVIRONMENT "QTEST_FUNCTION_TIMEOUT=1100000")
rotortwin_add_test(NAME KillTest SOURCES KillTest.cpp
  LIBS rotortwin_workbench LABELS gui TIMEOUT 1500)
add_dependencies(KillTest rotortwin)
# Issue 9: opening and saving on a worker with progress and Cancel (a cancelled open keeps the
# model, a cancelled or failed save keeps the old file), one locked recovery set per instance,
# the time-trace charts' plot areas aligned. Needs a display (xvfb-run).
rotortwin_add_test(NAME FileJobsGuiTest SOURCES FileJobsGuiTest.cpp
  LIBS rotortwin_workbench LABELS gui TIMEOUT 900)
# A recovery set left by the build before project version 2 (version-1 project and run data)
# is offered, converted and shown with its runs' numbers; a damaged one names the file and is
# kept. Needs a display.
rotortwin_add_test(NAME RecoveryVersion1GuiTest SOURCES RecoveryVersion1GuiTest.cpp
  LIBS rotortwin_workbench LABELS gui TIMEOUT 600)
