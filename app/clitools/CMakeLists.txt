# radar_clitools: what the command-line programs share (no Qt): the stop-signal thread and the
# token file, so that radar-record and radar-characterize stop and authenticate the same way.
add_library(radar_clitools STATIC stopsignal.cpp tokenfile.cpp)
target_include_directories(radar_clitools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radar_clitools PRIVATE Threads::Threads)
radar_set_warnings(radar_clitools)
set_target_properties(radar_clitools PROPERTIES AUTOMOC OFF)
