# radar_wire: reading the server's answers (text lines and definite-length blocks) from a byte
# stream, without sockets, so that both clients share one bounded parser and it can be fuzzed.
add_library(radar_wire STATIC answerreader.h answerreader.cpp answerkind.h answerkind.cpp)
target_include_directories(radar_wire PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radar_wire PRIVATE radar_core)
radar_set_warnings(radar_wire)
set_target_properties(radar_wire PROPERTIES AUTOMOC OFF)
