# radar_recording: recordings in SQLite (docs/recording-format.md). No Qt. The recorder, the
# reader and the replay source; the exporters live in app/export.
add_library(radar_recording STATIC
  framecursor.cpp
  framerow.cpp
  framewriterqueue.cpp
  recorder.cpp
  recordingreader.cpp
  recordingschema.cpp
  replaysource.cpp
  sqlitedb.cpp
  sqlitestatement.cpp
)
add_library(radar::recording ALIAS radar_recording)
target_include_directories(radar_recording PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radar_recording
  PUBLIC radar_core
  PRIVATE SQLite::SQLite3 nlohmann_json::nlohmann_json Threads::Threads)
radar_set_warnings(radar_recording)
