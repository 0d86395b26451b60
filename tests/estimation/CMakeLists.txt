# The tracking twin (src/sim/estimation): unbalance Kalman filter, change detection, residuals.
rotortwin_add_test(NAME test_estimation_tracking SOURCES TrackingFilterTest.cpp SimulatedRun.h
  LIBS rotortwin_sim LABELS unit)
# The step test end to end: samples published through a real mosquitto broker on 127.0.0.1
# (skipped, saying so, only when the mosquitto program is missing; scripts/setup.sh installs it).
rotortwin_add_test(NAME test_estimation_mqtt SOURCES TrackingMqttTest.cpp SampledStepRun.h SimulatedRun.h
  LIBS rotortwin_twin LABELS unit TIMEOUT 120)
# twin::LiveTwin, the use case over the tracker, fed with the stream's RevolutionVectors.
rotortwin_add_test(NAME test_estimation_live_twin SOURCES LiveTwinTest.cpp SimulatedRun.h
  LIBS rotortwin_twin LABELS unit)
# rotortwin-cli live with the tracking twin on a replayed step run.
if(TARGET rotortwin-cli)
  rotortwin_add_test(NAME test_estimation_cli SOURCES LiveCliTrackingTest.cpp SampledStepRun.h
    LIBS rotortwin_sim rotortwin_io LABELS unit TIMEOUT 180)
  target_compile_definitions(test_estimation_cli PRIVATE
    ROTORTWIN_CLI_PATH="$<TARGET_FILE:rotortwin-cli>")
  add_dependencies(test_estimation_cli rotortwin-cli)
endif()
