# Rig-log readers and writers: libmatio, libsndfile, zlib (MAT layout check), nlohmann-json
# (channel maps, JSON sample blocks), libmosquitto (MQTT live streams); no Qt, no VTK.
rotortwin_add_layer(rotortwin_io PUBLIC_LIBS rotortwin_core
  PRIVATE_LIBS rotortwin_model PkgConfig::MATIO PkgConfig::HDF5 PkgConfig::SNDFILE ZLIB::ZLIB
    nlohmann_json::nlohmann_json PkgConfig::MOSQUITTO
  Threads::Threads
  EXCLUDE_DIRS mat73reader)

# MAT v7.3 files are read by libmatio/libhdf5 in a child process (MatIsolatedReader.h): this
# small program, installed beside the others' private files (libexec/rotortwin). It is built
# from the MAT sources alone, so the io library can depend on it without a cycle.
add_executable(rotortwin-mat73-reader mat73reader/Mat73ReaderMain.cpp MatContents.cpp
  Mat73Storage.cpp MatIsolatedReader.cpp)
target_include_directories(rotortwin-mat73-reader PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotortwin-mat73-reader PRIVATE PkgConfig::MATIO PkgConfig::HDF5)
set_target_properties(rotortwin-mat73-reader PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/libexec/rotortwin)
rotortwin_target_defaults(rotortwin-mat73-reader)
install(TARGETS rotortwin-mat73-reader RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/rotortwin)
file(RELATIVE_PATH rotortwin_mat73_reader_from_bindir ${CMAKE_INSTALL_FULL_BINDIR}
  ${CMAKE_INSTALL_FULL_LIBEXECDIR}/rotortwin/rotortwin-mat73-reader)
target_compile_definitions(rotortwin_io PRIVATE
  ROTORTWIN_MAT73_READER_FROM_BINDIR="${rotortwin_mat73_reader_from_bindir}"
  ROTORTWIN_MAT73_READER_BUILD_PATH="$<TARGET_FILE:rotortwin-mat73-reader>")
add_dependencies(rotortwin_io rotortwin-mat73-reader)
