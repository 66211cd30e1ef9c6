# radar-export (cli.md) and the exporters it runs, kept in a library so the tests (and the GUI)
# can call them directly. HDF5's C API is enough.
find_package(HDF5 REQUIRED COMPONENTS C)
add_library(radar_exporters STATIC
  csvexporter.cpp
  hdf5exporter.cpp
  hdf5writer.cpp
  npyexporter.cpp
  npywriter.cpp
)
target_include_directories(radar_exporters PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radar_exporters
  PUBLIC radar_recording radar_core nlohmann_json::nlohmann_json
  PRIVATE HDF5::HDF5)
radar_set_warnings(radar_exporters)

add_executable(radar-export main.cpp)
target_link_libraries(radar-export PRIVATE radar_exporters)
radar_set_warnings(radar-export)
install(TARGETS radar-export RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
