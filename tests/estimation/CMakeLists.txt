# The tracking twin (src/sim/estimation): unbalance Kalman filter, change detection, residuals.
rotortwin_add_test(NAME test_estimation_tracking SOURCES TrackingFilterTest.cpp SimulatedRun.h
  LIBS rotortwin_sim LABELS unit)
# The step test end to end: samples published through a real mosquitto broker on 127.0.0.1
# (skipped, saying so, only when the mosquitto program is missing; scripts/setup.sh installs it).
rotortwin_add_test(NAME test_estimation_mqtt SOURCES TrackingMqttTest.cpp SimulatedRun.h
  LIBS rotortwin_sim rotortwin_io rotortwin_signal LABELS unit TIMEOUT 120)
