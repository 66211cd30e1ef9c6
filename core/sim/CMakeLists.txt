# radar_sim: the physical FMCW simulator and the scene format (no Qt).
add_library(radar_sim STATIC
  beampattern.cpp
  calibration.cpp
  echomodel.cpp
  geometry.cpp
  ifsynthesizer.cpp
  jsonreader.cpp
  materials.cpp
  moverpath.cpp
  noisesource.cpp
  receiver.cpp
  scene.cpp
  simulator.cpp
  trajectory.cpp
)
add_library(radar::sim ALIAS radar_sim)
target_include_directories(radar_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The materials measurement's rules, which the simulator is calibrated to obey.
target_link_libraries(radar_sim PUBLIC radar_core nlohmann_json::nlohmann_json PRIVATE radar_characterization)
radar_set_warnings(radar_sim)
