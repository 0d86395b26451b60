# Time-domain faults: force input from a rig-log time series, the breathing crack, and the
# simulate --force-file command line.
rotortwin_add_test(NAME test_faults_timeforce SOURCES TimeSeriesForceTest.cpp
  LIBS rotortwin_sim rotortwin_io LABELS unit)
rotortwin_add_test(NAME test_faults_crack SOURCES BreathingCrackTest.cpp
  LIBS rotortwin_sim LABELS unit)
if(TARGET rotortwin-cli)
  rotortwin_add_test(NAME test_faults_forcefile_cli SOURCES ForceFileCliTest.cpp
    LIBS rotortwin_sim nlohmann_json::nlohmann_json LABELS unit)
  target_compile_definitions(test_faults_forcefile_cli PRIVATE
    ROTORTWIN_CLI="$<TARGET_FILE:rotortwin-cli>")
  add_dependencies(test_faults_forcefile_cli rotortwin-cli)
endif()
