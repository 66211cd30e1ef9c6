cmake_minimum_required(VERSION 3.25)
project(radar-workbench VERSION 0.1.0 DESCRIPTION "FMCW radar workbench for the IGEP Radar Lambda" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every program lands in build/bin, the place cli.md promises.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# RADAR_SANITIZE (OFF, address, thread) and RADAR_FUZZ: cmake/RadarSanitizers.cmake.
option(RADAR_BUILD_GUI "Build the Qt programs (widgets/, app/, the Qt client)" ON)
option(RADAR_BUILD_TESTS "Build the GoogleTest suites" ON)
option(RADAR_BUILD_BENCH "Build radar-bench (Google Benchmark)" ON)

include(cmake/RadarWarnings.cmake)
# Install layout (bin, share, share/man): packaging/CMakeLists.txt.
include(GNUInstallDirs)

find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3F REQUIRED IMPORTED_TARGET fftw3f)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)

if(RADAR_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Network PrintSupport Test LinguistTools)
  # QCustomPlot's package needs Qt6::PrintSupport to exist before it is found.
  find_package(QCustomPlotQt6 REQUIRED)
  set(CMAKE_AUTOMOC ON)
endif()

# Version string shared by every program's --version and *IDN?.
configure_file(cmake/version.h.in ${CMAKE_BINARY_DIR}/generated/radar/version.h @ONLY)

if(RADAR_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()

add_subdirectory(core)
# RADAR_SKIP_PARTS leaves parts out of a build (e.g. "core/sim;driver"), for working on one
# part while another is mid-change.
set(RADAR_SKIP_PARTS "" CACHE STRING "Parts of the tree to leave out of this build")
foreach(part core/characterization core/sim core/recording core/mapping driver widgets app bench tests)
  if(part IN_LIST RADAR_SKIP_PARTS)
    continue()
  endif()
  # Parts are added as they come into existence, so the tree builds at every step.
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    if(part STREQUAL "bench" AND NOT RADAR_BUILD_BENCH)
      continue()
    endif()
    if(part STREQUAL "tests" AND NOT RADAR_BUILD_TESTS)
      continue()
    endif()
    if(part STREQUAL "widgets" AND NOT RADAR_BUILD_GUI)
      continue()
    endif()
    add_subdirectory(${part})
  endif()
endforeach()

# What `cmake --install` puts beside the programs (scenes, man pages, desktop files), and the
# Debian packages (scripts/package.sh).
add_subdirectory(packaging)
include(cmake/RadarPackaging.cmake)
# The Python examples for lab users, each run by the tests against a real server.
add_subdirectory(examples)
