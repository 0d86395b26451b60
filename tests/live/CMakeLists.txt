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
if(TARGET rotortwin-cli)
  rotortwin_add_test(NAME live_cli_test SOURCES LiveCliTest.cpp
    LIBS rotortwin_io LABELS unit TIMEOUT 180)
  target_compile_definitions(live_cli_test PRIVATE ROTORTWIN_CLI_PATH="$<TARGET_FILE:rotortwin-cli>")
  add_dependencies(live_cli_test rotortwin-cli)
  # Its real-time throughput check (blocks a second of a live stream) holds in the release
  # build only: under the sanitizers the twin runs slower than real time by the cost of the
  # instrumentation, not by a defect.
  if(ROTORTWIN_SANITIZER)
    target_compile_definitions(live_cli_test PRIVATE ROTORTWIN_SANITIZED_BUILD=1)
  endif()
endif()
# The live twin through rotortwin-cli live and through the Live panel's worker on the same
# replay: the same per-revolution speed, 1X per probe and estimated unbalance.
if(TARGET rotortwin-cli AND TARGET rotortwin_workbench)
  rotortwin_add_test(NAME live_front_ends_test SOURCES LiveFrontEndsAgreeTest.cpp
    LIBS rotortwin_workbench rotortwin_twin nlohmann_json::nlohmann_json LABELS unit data
    TIMEOUT 300)
  target_compile_definitions(live_front_ends_test PRIVATE
    ROTORTWIN_CLI_PATH="$<TARGET_FILE:rotortwin-cli>")
  add_dependencies(live_front_ends_test rotortwin-cli)
endif()
# The Live panel's worker through a scripted run-up with lost, late, stalled, re-rated and lost-
# channel blocks: all said and survived, Bode points during the run-up, 3D deflection, recording.
if(TARGET rotortwin_workbench)
  rotortwin_add_test(NAME live_session_runup_test SOURCES LiveSessionRunUpTest.cpp
    LIBS rotortwin_workbench rotortwin_twin LABELS unit TIMEOUT 300)
endif()
