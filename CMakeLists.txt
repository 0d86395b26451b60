cmake_minimum_required(VERSION 3.25)
# C is enabled because Debian's VTK CMake package needs it for its MPI::MPI_C lookup.
project(RotorTwin VERSION 0.1.0 LANGUAGES C CXX
  DESCRIPTION "Digital-twin workbench for rotor test rigs")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ROTORTWIN_BUILD_TESTS "Build the QtTest suites" ON)
option(ROTORTWIN_BUILD_GUI "Build the Qt/VTK workbench" ON)
option(ROTORTWIN_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
set(ROTORTWIN_SANITIZER "" CACHE STRING "Sanitizers for the dev build, e.g. address,undefined")
option(ROTORTWIN_SANITIZER_STATIC_RUNTIME
  "Link GCC's sanitizer runtimes statically into each program (UBSan log_path works)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(RotorTwinTarget)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Spectra (libspectra-dev, header-only): the sparse shift-invert eigen solver of the modal basis.
find_package(spectra 1.0 REQUIRED CONFIG)
find_package(nlohmann_json 3.11 REQUIRED)
# CLI11 (libcli11-dev, header-only): the command-line parser of rotortwin-cli.
find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
# libhdf5 (serial; a dependency of libmatio-dev): asked directly which chunks of a MAT v7.3
# variable were written (io/Mat73Storage.h), which matio cannot say.
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5-serial)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
# MQTT client for live sample streams (src/io/MqttStream.h); Debian libmosquitto-dev.
pkg_check_modules(MOSQUITTO REQUIRED IMPORTED_TARGET libmosquitto)
# zlib (a dependency of libmatio-dev): the MAT layout check inflates compressed variables.
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)

# Qt is needed by the tests (QtTest) even without the GUI.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Test)
if(ROTORTWIN_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets Charts Svg
    PrintSupport LinguistTools)
  # Only the VTK modules the 3D view uses (keeps the build and CI lean).
  find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel FiltersSources
    FiltersCore FiltersGeneral RenderingCore RenderingOpenGL2 RenderingFreeType)
endif()

add_subdirectory(src/core)
add_subdirectory(src/model)
add_subdirectory(src/signal)
add_subdirectory(src/sim)
add_subdirectory(src/io)
add_subdirectory(src/twin)
if(ROTORTWIN_BUILD_GUI)
  foreach(layer views workbench)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${layer}/CMakeLists.txt)
      add_subdirectory(src/${layer})
    endif()
  endforeach()
endif()
add_subdirectory(app)
include(RotorTwinPackaging)

if(ROTORTWIN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ROTORTWIN_BUILD_FUZZERS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/CMakeLists.txt)
  add_subdirectory(tests/fuzz)
endif()
