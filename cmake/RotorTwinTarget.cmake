# Common settings for every RotorTwin target: warnings and the optional sanitizers, set per
# target (never globally).
function(rotortwin_target_defaults target)
  target_compile_options(${target} PRIVATE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wno-deprecated-enum-enum-conversion>)
  if(ROTORTWIN_SANITIZER)
    target_compile_options(${target} PRIVATE -fsanitize=${ROTORTWIN_SANITIZER}
      -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=${ROTORTWIN_SANITIZER})
    # GCC's runtimes linked statically into each program (`asan` preset): as the two shared
    # libraries libasan.so interposes libubsan.so's report-path entry point, so UBSan writes its
    # reports to standard error whatever UBSAN_OPTIONS log_path says, and the report of a
    # program a test starts (rotortwin-cli, the MAT v7.3 child) whose standard error the test
    # reads or discards is lost. Linked statically each has its own copy and UBSan honours
    # log_path (checked with gcc 12.2: a signed overflow lands in log_path.<exe>.<pid>).
    # Not with the GUI (`dev`): its VTK module, an instrumented shared object, needs the shared
    # runtime.
    if(ROTORTWIN_SANITIZER_STATIC_RUNTIME AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_link_options(${target} PRIVATE
        $<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:-static-libasan;-static-libubsan>)
    endif()
  endif()
endfunction()

# A layer library from every .cpp below its folder (helpers add files without editing this).
# Usage: rotortwin_add_layer(NAME dir PUBLIC_LIBS ... PRIVATE_LIBS ...)
function(rotortwin_add_layer name)
  cmake_parse_arguments(ARG "" "" "PUBLIC_LIBS;PRIVATE_LIBS;EXCLUDE_DIRS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
  # Subfolders that are targets of their own (e.g. a module loaded at run time).
  foreach(dir ${ARG_EXCLUDE_DIRS})
    list(FILTER sources EXCLUDE REGEX "^${CMAKE_CURRENT_SOURCE_DIR}/${dir}/")
  endforeach()
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_PRIVATE_LIBS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  rotortwin_target_defaults(${name})
endfunction()
