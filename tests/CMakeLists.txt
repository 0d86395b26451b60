# QtTest suites, one executable per feature, labelled by family:
#   unit    plain library tests (no display)
#   gui     widget tests (run under Xvfb by scripts/test.sh)
#   render  OpenGL/VTK image tests (Xvfb)
#   data    tests on the real measured files in tests/data/real
set(ROTORTWIN_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(ROTORTWIN_MODELS_DIR ${PROJECT_SOURCE_DIR}/models)

# rotortwin_add_test(NAME name SOURCES a.cpp ... LIBS lib ... LABELS unit ... [TIMEOUT s]
#                    [SANITIZER_TIMEOUT s])
# SANITIZER_TIMEOUT replaces the sanitizer build's 8 x TIMEOUT for a test whose release TIMEOUT
# is generous already (a hang should not hold the pass for 8 x 10 minutes).
function(rotortwin_add_test)
  cmake_parse_arguments(ARG "" "NAME;TIMEOUT;SANITIZER_TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE Qt6::Test ${ARG_LIBS})
  set_target_properties(${ARG_NAME} PROPERTIES AUTOMOC ON)
  target_include_directories(${ARG_NAME} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${ARG_NAME} PRIVATE
    ROTORTWIN_TEST_DATA_DIR="${ROTORTWIN_TEST_DATA_DIR}"
    ROTORTWIN_MODELS_DIR="${ROTORTWIN_MODELS_DIR}"
    ROTORTWIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ROTORTWIN_BINARY_DIR="${PROJECT_BINARY_DIR}")
  rotortwin_target_defaults(${ARG_NAME})
  # A home of its own for each test, emptied before it starts (run-in-fresh-home.sh says why).
  add_test(NAME ${ARG_NAME}
           COMMAND ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/run-in-fresh-home.sh
                   ${PROJECT_BINARY_DIR}/test-homes/${ARG_NAME} $<TARGET_FILE:${ARG_NAME}>)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  # Debug code under AddressSanitizer runs 5-20x slower than the release build: the sanitizer
  # pass (scripts/test.sh --sanitizers) gives each test that much more time.
  if(ROTORTWIN_SANITIZER AND ARG_SANITIZER_TIMEOUT)
    set(ARG_TIMEOUT ${ARG_SANITIZER_TIMEOUT})
  elseif(ROTORTWIN_SANITIZER)
    math(EXPR ARG_TIMEOUT "${ARG_TIMEOUT} * 8")
  endif()
  set_tests_properties(${ARG_NAME} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
  # QtTest's own watchdog stops a test function after 300 s (QTEST_FUNCTION_TIMEOUT); the test's
  # TIMEOUT above is the limit that counts. KillTest::killDuringSaveKeepsTheOldOrTheNewFile (four
  # starts of the real program) was stopped by it at load 13 with the test niced. A test that
  # sets ENVIRONMENT itself replaces this.
  math(EXPR function_timeout_ms "${ARG_TIMEOUT} * 1000")
  set_property(TEST ${ARG_NAME} APPEND PROPERTY ENVIRONMENT
               "QTEST_FUNCTION_TIMEOUT=${function_timeout_ms}")
endfunction()

# One folder per layer or feature; each owns its CMakeLists.txt.
set(test_dirs arch model sim response io signal modal faults estimation balancing cli live twin)
if(ROTORTWIN_BUILD_GUI)
  list(APPEND test_dirs views gui package)
endif()
foreach(dir ${test_dirs})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
