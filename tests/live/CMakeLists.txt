# The live twin's streaming side (issue 14): sources, stream monitor, recorder (src/io) and the
# per-revolution processing (src/signal), on synthetic signals with closed-form answers and on
# the shipped sample log against the offline order-tracking path.
rotortwin_add_test(NAME live_revolution_tracker_test SOURCES RevolutionTrackerTest.cpp
  LIBS rotortwin_signal LABELS unit)
rotortwin_add_test(NAME live_stream_test SOURCES LiveStreamTest.cpp
  LIBS rotortwin_io rotortwin_signal LABELS unit)
