# radar_driver: the radar server library (no Qt) with its backends, and the lambda-radard program.
add_library(radar_driver STATIC
  acquisitionengine.cpp
  backendfactory.cpp
  commandhandler.cpp
  commandmeasure.cpp
  fakebackend.cpp
  framering.cpp
  installpaths.cpp
  linuxspidevice.cpp
  listenpolicy.cpp
  motionaxis.cpp
  motiondevices.cpp
  orionregisters.cpp
  radarserver.cpp
  servercore.cpp
  simbackend.cpp
  spidevbackend.cpp
  taskworker.cpp
  tonegenerator.cpp
)
target_include_directories(radar_driver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radar_driver PUBLIC radar_protocol radar_core PRIVATE Threads::Threads nlohmann_json::nlohmann_json)
# Where the default scene (resources/scenes/default.json) is looked for.
target_compile_definitions(radar_driver PRIVATE RADAR_SOURCE_DIR_DEFAULT="${PROJECT_SOURCE_DIR}")
if(TARGET radar_sim)
  target_link_libraries(radar_driver PRIVATE radar_sim)
  target_compile_definitions(radar_driver PRIVATE RADAR_HAVE_SIM=1)
endif()
if(TARGET radar_recording)
  target_sources(radar_driver PRIVATE replaybackend.cpp)
  target_link_libraries(radar_driver PRIVATE radar_recording)
  target_compile_definitions(radar_driver PRIVATE RADAR_HAVE_RECORDING=1)
endif()
radar_set_warnings(radar_driver)

add_executable(lambda-radard main.cpp)
target_link_libraries(lambda-radard PRIVATE radar_driver)
radar_set_warnings(lambda-radard)
install(TARGETS lambda-radard RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
set_target_properties(radar_driver PROPERTIES AUTOMOC OFF)
set_target_properties(lambda-radard PROPERTIES AUTOMOC OFF)
