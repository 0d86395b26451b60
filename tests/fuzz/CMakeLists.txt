# libFuzzer targets, one per parser (ROTORTWIN_BUILD_FUZZERS=ON, preset `fuzz`, clang):
#   cmake --preset fuzz && cmake --build --preset fuzz
#   build/fuzz/tests/fuzz/fuzz_csv -max_total_time=60 tests/fuzz/corpus/csv
# scripts/fuzz.sh builds and runs every target for a bounded time (CI runs it).
# The io sources are compiled again here with the fuzzer and address/undefined sanitizers, so
# the parsers are instrumented while the rest of the tree is not. The corpus in corpus/<parser>
# is replayed by the ordinary test io_fuzz_corpus_test.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): use the `fuzz` preset")
endif()
get_filename_component(RT_ROOT ${CMAKE_CURRENT_LIST_DIR}/../.. ABSOLUTE)
# The model layer too: the model reader has its own target, and io's JSON errors use it.
file(GLOB io_sources CONFIGURE_DEPENDS ${RT_ROOT}/src/io/*.cpp ${RT_ROOT}/src/model/*.cpp)
add_library(rotortwin_io_fuzz STATIC ${io_sources})
target_include_directories(rotortwin_io_fuzz PUBLIC ${RT_ROOT}/src ${CMAKE_CURRENT_LIST_DIR})
target_compile_features(rotortwin_io_fuzz PUBLIC cxx_std_20)
set(fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer -g)
target_compile_options(rotortwin_io_fuzz PUBLIC ${fuzz_flags})
target_link_options(rotortwin_io_fuzz PUBLIC -fsanitize=address,undefined)
target_link_libraries(rotortwin_io_fuzz PUBLIC PkgConfig::MATIO PkgConfig::HDF5 PkgConfig::SNDFILE ZLIB::ZLIB
  nlohmann_json::nlohmann_json Threads::Threads)
foreach(parser Csv Lvm Uff ChannelMap Model Mat Wav VectorTable VectorMapping VectorsFile)
  string(TOLOWER ${parser} lower)
  add_executable(fuzz_${lower} ${CMAKE_CURRENT_LIST_DIR}/Fuzz${parser}.cpp)
  target_link_libraries(fuzz_${lower} PRIVATE rotortwin_io_fuzz)
  target_link_options(fuzz_${lower} PRIVATE -fsanitize=fuzzer)
endforeach()
# The project file: the workbench's reader (Qt Core JSON; the embedded model through the model
# reader above), compiled here on its own so that no GUI library is needed.
# Runs are run documents (twin/RunDocument.cpp, headers of sim for the whirl and Eigen).
add_executable(fuzz_project ${CMAKE_CURRENT_LIST_DIR}/FuzzProject.cpp
  ${RT_ROOT}/src/workbench/Project.cpp ${RT_ROOT}/src/workbench/ProjectVersion1.cpp
  ${RT_ROOT}/src/workbench/JsonBridge.cpp ${RT_ROOT}/src/workbench/FileSizeLimit.cpp
  ${RT_ROOT}/src/twin/RunDocument.cpp)
target_link_libraries(fuzz_project PRIVATE rotortwin_io_fuzz Qt6::Core Eigen3::Eigen)
target_link_options(fuzz_project PRIVATE -fsanitize=fuzzer)
# MAT v7.3 files are read in a child process (src/io/MatIsolatedReader.h): fuzz_mat starts this
# build of the reader program. It is built like the release one, without sanitizers: what it
# prints goes nowhere and its crash becomes the parent's "file is damaged" error, so what the
# fuzzer checks is the parent (the layout check, the pipe's answer, the channels made from it)
# against whatever libhdf5 returns, as in a release build; and an ASan child costs twice the
# start-up time per input (66 against 31 ms CPU measured here).
add_executable(fuzz_mat73_reader ${RT_ROOT}/src/io/mat73reader/Mat73ReaderMain.cpp
  ${RT_ROOT}/src/io/MatContents.cpp ${RT_ROOT}/src/io/Mat73Storage.cpp
  ${RT_ROOT}/src/io/MatIsolatedReader.cpp)
target_include_directories(fuzz_mat73_reader PRIVATE ${RT_ROOT}/src)
target_compile_features(fuzz_mat73_reader PRIVATE cxx_std_20)
target_link_libraries(fuzz_mat73_reader PRIVATE PkgConfig::MATIO PkgConfig::HDF5)
target_compile_definitions(rotortwin_io_fuzz PRIVATE
  ROTORTWIN_MAT73_READER_BUILD_PATH="$<TARGET_FILE:fuzz_mat73_reader>")
add_dependencies(rotortwin_io_fuzz fuzz_mat73_reader)
