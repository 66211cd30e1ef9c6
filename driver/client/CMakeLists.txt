# radar_client: the asynchronous Qt Network client for the GUI.
add_library(radar_client STATIC radarclient.h radarclient.cpp)
target_include_directories(radar_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radar_client PUBLIC Qt6::Core Qt6::Network radar_core PRIVATE radar_wire radar_syncclient nlohmann_json::nlohmann_json)
radar_set_warnings(radar_client)
