rotortwin_add_test(NAME test_faults_monitor SOURCES ResidualMonitorTest.cpp
  LIBS rotortwin_sim rotortwin_signal rotortwin_twin LABELS unit)
