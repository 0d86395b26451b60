# Fault models, load-case study, Monte Carlo, model updating, fault-force identification and
# twin diagnosis (src/sim/faults, src/sim/updating) and their CLI commands.
rotortwin_add_test(NAME test_faults_identify SOURCES FaultForceIdentifierTest.cpp
  LIBS rotortwin_sim LABELS unit)
foreach(t study updating models monitor cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${t}.cmake)
  endif()
endforeach()
include(${CMAKE_CURRENT_SOURCE_DIR}/timedomain.cmake)
