# The tracking twin (src/sim/estimation): unbalance Kalman filter, change detection, residuals.
rotortwin_add_test(NAME test_estimation_tracking SOURCES TrackingFilterTest.cpp SimulatedRun.h
  LIBS rotortwin_sim LABELS unit)
# The step test end to end: samples published through a real mosquitto broker on 127.0.0.1
# (skipped, saying so, only when the mosquitto program is missing; scripts/setup.sh installs it).
rotortwin_add_test(NAME test_estimation_mqtt SOURCES TrackingMqttTest.cpp SimulatedRun.h
  LIBS rotortwin_twin LABELS unit TIMEOUT 120)
# twin::LiveTwin, the use case over the tracker, fed with the stream's RevolutionVectors.
rotortwin_add_test(NAME test_estimation_live_twin SOURCES LiveTwinTest.cpp SimulatedRun.h
  LIBS rotortwin_twin LABELS unit)
