# recording_tests: the recorder, reader, replay source and exporters end to end.
set(recording_test_sources
  corrupt_test.cpp
  crash_test.cpp
  gaps_test.cpp
  migration_test.cpp
  replaysource_test.cpp
  roundtrip_test.cpp
)
radar_add_test_suite(recording_tests
  SOURCES ${recording_test_sources}
  LIBS radar_recording radar_core SQLite::SQLite3 nlohmann_json::nlohmann_json)
