# Finite-element core and modal analyses: validation against closed forms and textbook examples.
rotortwin_add_test(NAME test_sim_beam SOURCES BeamElementTest.cpp TestRotors.h
  LIBS rotortwin_sim LABELS unit)
rotortwin_add_test(NAME test_sim_modal SOURCES ModalAnalysisTest.cpp TestRotors.h
  LIBS rotortwin_sim LABELS unit)
if(TARGET rotortwin-cli)
  rotortwin_add_test(NAME test_sim_cli SOURCES ModalCliTest.cpp LIBS Qt6::Core LABELS unit)
  target_compile_definitions(test_sim_cli PRIVATE ROTORTWIN_CLI_PATH="$<TARGET_FILE:rotortwin-cli>")
  add_dependencies(test_sim_cli rotortwin-cli)
endif()
rotortwin_add_test(NAME test_sim_damping SOURCES DampingModelsTest.cpp
  LIBS rotortwin_sim LABELS unit)
rotortwin_add_test(NAME test_sim_conditioning SOURCES ModelConditioningTest.cpp
  LIBS rotortwin_sim LABELS unit)
if(TARGET rotortwin-cli)
  rotortwin_add_test(NAME test_sim_conditioning_cli SOURCES ConditioningCliTest.cpp
    LIBS Qt6::Core LABELS unit)
  target_compile_definitions(test_sim_conditioning_cli PRIVATE
    ROTORTWIN_CLI_PATH="$<TARGET_FILE:rotortwin-cli>")
  add_dependencies(test_sim_conditioning_cli rotortwin-cli)
endif()
