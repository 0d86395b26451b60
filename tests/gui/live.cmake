# The Live panel (issue 14): a replay of the shipped simulated run through the real main window
# (Analysis > Live), every view looked at, the recording read back, the sound-card list.
rotortwin_add_test(NAME LivePanelGuiTest SOURCES LivePanelGuiTest.cpp
  LIBS rotortwin_workbench LABELS gui TIMEOUT 600)
