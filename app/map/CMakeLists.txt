# radar-map: map a recording or a simulated scene drive (docs/cli.md).
# radar_mapinputs: frames and drives into the mapping engine, shared with the workbench's live
# map (one implementation of frame -> measurement) and the tests.
add_library(radar_mapinputs STATIC mapinputs.cpp framemeasurer.cpp)
target_include_directories(radar_mapinputs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radar_mapinputs PUBLIC radar_mapping radar_core PRIVATE radar_sim radar_recording nlohmann_json::nlohmann_json)
radar_set_warnings(radar_mapinputs)
add_executable(radar-map main.cpp mapoptions.cpp)
target_link_libraries(radar-map PRIVATE radar_mapinputs radar_mapping radar_sim radar_recording radar_core nlohmann_json::nlohmann_json)
radar_set_warnings(radar-map)
install(TARGETS radar-map RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
