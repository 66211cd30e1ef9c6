# radar_mapping: the occupancy-grid mapping engine (thesis chapter 5) and its baseline, map
# output (ROS map_server YAML + PGM, colour PNG) and the map-quality evaluation. No Qt.
# libpng writes the colour PNG; zlib is what the output tests decode it with.
find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)
# A static library's private dependencies reach its consumers' link lines, so the imported
# targets must be visible everywhere.
set_target_properties(ZLIB::ZLIB PNG::PNG PROPERTIES IMPORTED_GLOBAL TRUE)
add_library(radar_mapping STATIC
  echobearing.cpp
  echoprior.cpp
  focusedmapper.cpp
  groundtruth.cpp
  idealprofile.cpp
  logoddsmapper.cpp
  mapgrid.cpp
  mapper.cpp
  mappingparams.cpp
  mapquality.cpp
  mapwriter.cpp
  measurement.cpp
  pngwriter.cpp
  profileinterpreter.cpp
  qualityimage.cpp
  radarmapper.cpp
  shadowrays.cpp
  squarewall.cpp
  tilelog.cpp
  wallbridge.cpp
)
add_library(radar::mapping ALIAS radar_mapping)
target_include_directories(radar_mapping PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radar_mapping
  PUBLIC radar_core nlohmann_json::nlohmann_json
  PRIVATE PNG::PNG)
radar_set_warnings(radar_mapping)
# The thesis engine's row passes (radarmapper.cpp) vectorise only when sqrt need not set errno
# and floating point may not trap: it never does here, and neither option changes a result.
# -Wno-psabi: its eight-lane helpers are inline and internal, no vector crosses an ABI boundary.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(radarmapper.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-Wno-psabi")
endif()
