# radar_client: the asynchronous Qt Network client for the GUI, its device API and the
# characterization procedures' Instrument over it (qtinstrument.h).
add_library(radar_client STATIC radarclient.h radarclient.cpp radardevices.h radardevices.cpp qtinstrument.h qtinstrument.cpp)
target_include_directories(radar_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radar_client PUBLIC Qt6::Core Qt6::Network radar_core radar_characterization PRIVATE radar_wire radar_syncclient nlohmann_json::nlohmann_json)
radar_set_warnings(radar_client)
