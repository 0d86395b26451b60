# The live twin's streaming side (issue 14): sources, stream monitor, recorder (src/io) and the
# per-revolution processing (src/signal), on synthetic signals with closed-form answers and on
# the shipped sample log against the offline order-tracking path.
rotortwin_add_test(NAME live_revolution_tracker_test SOURCES RevolutionTrackerTest.cpp
  LIBS rotortwin_signal LABELS unit)
rotortwin_add_test(NAME live_stream_test SOURCES LiveStreamTest.cpp
  LIBS rotortwin_io rotortwin_signal LABELS unit)
# MQTT through a real mosquitto broker the test starts on 127.0.0.1 at a free port (skipped,
# saying so, only when the mosquitto program is missing; scripts/setup.sh installs it).
rotortwin_add_test(NAME live_mqtt_test SOURCES MqttStreamTest.cpp
  LIBS rotortwin_io rotortwin_signal LABELS unit TIMEOUT 120)
