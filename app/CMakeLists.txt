# Thin mains over the libraries. Command and benchmark modules register themselves
# (see cli/CommandRegistry.h, bench/BenchRegistry.h), so each layer adds its own file.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.h)
add_executable(rotortwin-cli ${cli_sources})
target_link_libraries(rotortwin-cli PRIVATE rotortwin_model rotortwin_sim rotortwin_signal
  rotortwin_io rotortwin_twin nlohmann_json::nlohmann_json CLI11::CLI11)
rotortwin_target_defaults(rotortwin-cli)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cli/HelpText.cpp PROPERTIES
  COMPILE_DEFINITIONS ROTORTWIN_VERSION="${PROJECT_VERSION}")

file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.h)
add_executable(rotortwin-bench ${bench_sources})
target_link_libraries(rotortwin-bench PRIVATE rotortwin_twin rotortwin_model rotortwin_sim rotortwin_signal
  rotortwin_io nlohmann_json::nlohmann_json)
# The shipped models are read from share/rotortwin when installed (relative to bin/), else from
# the source tree.
file(RELATIVE_PATH rotortwin_bin_to_data /prefix/${CMAKE_INSTALL_BINDIR}
  /prefix/${CMAKE_INSTALL_DATADIR}/rotortwin)
target_compile_definitions(rotortwin-bench PRIVATE
  ROTORTWIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ROTORTWIN_BIN_TO_DATA="${rotortwin_bin_to_data}")
rotortwin_target_defaults(rotortwin-bench)
# The Live panel's sample-to-screen latency (bench/BenchLiveGui.cpp) needs the workbench.
if(TARGET rotortwin_workbench)
  target_link_libraries(rotortwin-bench PRIVATE rotortwin_workbench)
  target_compile_definitions(rotortwin-bench PRIVATE ROTORTWIN_BENCH_GUI)
endif()
# Timings under a sanitizer say nothing; the sanitizer pass (scripts/test.sh) does not build it.
if(ROTORTWIN_SANITIZER)
  set_target_properties(rotortwin-bench PROPERTIES EXCLUDE_FROM_ALL ON)
endif()

if(ROTORTWIN_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt)
  add_subdirectory(gui)
endif()
