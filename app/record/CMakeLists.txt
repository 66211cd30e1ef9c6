# radar-record (cli.md): continuous acquisition from a radar server into a recording, through
# the driver's synchronous client.
add_executable(radar-record main.cpp recordsession.cpp)
target_link_libraries(radar-record PRIVATE radar_recording radar_syncclient radar_clitools radar_core nlohmann_json::nlohmann_json
  Threads::Threads)
radar_set_warnings(radar-record)
install(TARGETS radar-record RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
