# The Live panel (issue 14): a replay of the shipped simulated run through the real main window
# (Analysis > Live), every view looked at, the recording read back, the sound-card list.
rotortwin_add_test(NAME LivePanelGuiTest SOURCES LivePanelGuiTest.cpp
  LIBS rotortwin_workbench LABELS gui TIMEOUT 600)
# The sound-card input without a sound card: synthetic PCM (int16, int32, uint8, float) through
# a QBuffer to sample blocks and through the Live panel's worker; the panel's "no sound input"
# note on the real widget.
rotortwin_add_test(NAME LiveSoundInputTest SOURCES LiveSoundInputTest.cpp
  LIBS rotortwin_workbench LABELS gui TIMEOUT 300)
# The Live panel's 3D shaft rendered off the GUI thread, turned, reset and zoomed with the mouse.
rotortwin_add_test(NAME LiveShaftViewTest SOURCES LiveShaftViewTest.cpp
  LIBS rotortwin_workbench LABELS gui TIMEOUT 300)
