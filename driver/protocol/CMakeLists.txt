# radar_protocol: SCPI syntax, error queue and message framing. No Qt: the server runs on the
# radar's embedded Linux.
add_library(radar_protocol STATIC
  commandtable.cpp
  constanttime.cpp
  errorqueue.cpp
  messageframer.cpp
  parameters.cpp
  scpierror.cpp
  scpiparser.cpp
)
target_include_directories(radar_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radar_protocol PUBLIC radar_core)
radar_set_warnings(radar_protocol)
set_target_properties(radar_protocol PROPERTIES AUTOMOC OFF)
