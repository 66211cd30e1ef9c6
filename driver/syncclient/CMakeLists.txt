# radar_syncclient: blocking client for the command-line tools and scripts (no Qt).
add_library(radar_syncclient STATIC syncclient.cpp syncdevices.cpp configcommands.cpp)
target_include_directories(radar_syncclient PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radar_syncclient PUBLIC radar_core radar_wire)
radar_set_warnings(radar_syncclient)
set_target_properties(radar_syncclient PROPERTIES AUTOMOC OFF)
