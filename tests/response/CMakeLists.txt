# Forced response: harmonic (unbalance, nx loads, adaptive speed grid), time response
# (state space, Newmark, reduced basis), speed-controlled runs, and the CLI commands.
rotortwin_add_test(NAME test_response_harmonic SOURCES HarmonicResponseTest.cpp
  LIBS rotortwin_sim LABELS unit)
rotortwin_add_test(NAME test_response_time SOURCES TimeResponseTest.cpp
  LIBS rotortwin_sim LABELS unit)
rotortwin_add_test(NAME test_response_speed_control SOURCES SpeedControlTest.cpp
  LIBS rotortwin_sim LABELS unit)
rotortwin_add_test(NAME test_response_rotor SOURCES RotorResponseTest.cpp
  LIBS rotortwin_sim LABELS unit)
if(TARGET rotortwin-cli)
  rotortwin_add_test(NAME test_response_cli SOURCES CliResponseTest.cpp
    LIBS rotortwin_sim nlohmann_json::nlohmann_json LABELS unit)
  target_compile_definitions(test_response_cli PRIVATE
    ROTORTWIN_CLI="$<TARGET_FILE:rotortwin-cli>")
  add_dependencies(test_response_cli rotortwin-cli)
endif()
rotortwin_add_test(NAME test_response_live SOURCES LiveResponseModelTest.cpp
  LIBS rotortwin_sim LABELS unit)
