# radar-map: map a recording or a simulated scene drive (docs/cli.md).
add_executable(radar-map main.cpp mapinputs.cpp mapoptions.cpp)
target_link_libraries(radar-map PRIVATE radar_mapping radar_sim radar_recording radar_core nlohmann_json::nlohmann_json)
radar_set_warnings(radar-map)
install(TARGETS radar-map RUNTIME DESTINATION bin)
