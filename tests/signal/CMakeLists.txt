# Signal-processing tests: synthetic signals with closed-form answers (unit) and the CWRU
# bearing files (data). The modal-identification tests live in tests/modal.
rotortwin_add_test(NAME test_signal_spectrum SOURCES SpectrumTest.cpp
  LIBS rotortwin_signal LABELS unit)
rotortwin_add_test(NAME test_signal_orbit SOURCES OrbitTest.cpp
  LIBS rotortwin_signal LABELS unit)
rotortwin_add_test(NAME test_signal_keyphasor SOURCES KeyphasorTest.cpp
  LIBS rotortwin_signal LABELS unit)
rotortwin_add_test(NAME test_signal_overall SOURCES OverallValuesTest.cpp
  LIBS rotortwin_signal LABELS unit)
rotortwin_add_test(NAME test_signal_bearing SOURCES BearingTest.cpp
  LIBS rotortwin_signal LABELS unit)
# Which part the bearing rules name and when they say "type unclear" (synthetic calibration set).
rotortwin_add_test(NAME test_signal_bearing_calibration SOURCES BearingCalibrationTest.cpp
  LIBS rotortwin_signal LABELS unit)
rotortwin_add_test(NAME test_signal_cwru SOURCES CwruBearingTest.cpp
  LIBS rotortwin_signal rotortwin_io LABELS data)
if(TARGET rotortwin-cli AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/SignalCliTest.cpp)
  rotortwin_add_test(NAME test_signal_cli SOURCES SignalCliTest.cpp
    LIBS Qt6::Core PkgConfig::MATIO LABELS data)
  target_compile_definitions(test_signal_cli PRIVATE
    ROTORTWIN_CLI_PATH="$<TARGET_FILE:rotortwin-cli>")
  add_dependencies(test_signal_cli rotortwin-cli)
endif()
