rotortwin_add_test(NAME test_faults_updating SOURCES ModelUpdaterTest.cpp
  LIBS rotortwin_sim LABELS unit)
rotortwin_add_test(NAME test_faults_runup_fit SOURCES RunUpFitTest.cpp
  LIBS rotortwin_sim rotortwin_io LABELS unit data)
