# radar-characterize (cli.md): the characterization procedures of core/characterization run
# headless against a radar server through the sync client's device API, every run recorded.
add_executable(radar-characterize
  main.cpp
  characterizeoptions.cpp
  characterizerun.cpp
  handprompt.cpp
  recordedrun.cpp
  reportfiles.cpp
  runobserver.cpp
  runrecorder.cpp
  spectrummaker.cpp
  syncinstrument.cpp)
target_link_libraries(radar-characterize PRIVATE radar_characterization radar_recording radar_syncclient radar_core
  nlohmann_json::nlohmann_json Threads::Threads)
radar_set_warnings(radar-characterize)
install(TARGETS radar-characterize)
