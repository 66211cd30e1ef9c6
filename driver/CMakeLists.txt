# driver/: SCPI protocol code, the radar server lambda-radard with its backends, and the clients.
add_subdirectory(protocol)
add_subdirectory(server)
add_subdirectory(wire)
add_subdirectory(syncclient)
if(RADAR_BUILD_GUI)
  add_subdirectory(client)
endif()
# libFuzzer target for the command parser: only with clang (configure with CC=clang CXX=clang++).
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
