# recording_tests: the recorder, reader, replay source and exporters end to end.
set(recording_test_sources
  corrupt_test.cpp
  crash_test.cpp
  gaps_test.cpp
  migration_test.cpp
  oddvalues_test.cpp
  replaysource_test.cpp
  roundtrip_test.cpp
  timejump_test.cpp
  unknownangle_test.cpp
  writerqueue_test.cpp
)
set(recording_test_libs radar_recording radar_core SQLite::SQLite3 nlohmann_json::nlohmann_json)
# The exporters' tests join when app/export is part of the build.
if(TARGET radar_exporters)
  find_package(HDF5 REQUIRED COMPONENTS C)
  list(APPEND recording_test_sources export_test.cpp exportjson_test.cpp)
  list(APPEND recording_test_libs radar_exporters HDF5::HDF5)
endif()
# radar-record end to end needs the sync client (and runs lambda-radard when it is built).
if(TARGET radar_syncclient)
  list(APPEND recording_test_sources recordcli_test.cpp)
  list(APPEND recording_test_libs radar_syncclient)
endif()
radar_add_test_suite(recording_tests
  SOURCES ${recording_test_sources}
  LIBS ${recording_test_libs})
# The command-line tests run the programs from build/bin.
foreach(program radar-export radar-record lambda-radard)
  if(TARGET ${program})
    add_dependencies(recording_tests ${program})
  endif()
endforeach()
