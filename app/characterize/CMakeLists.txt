# radar-characterize (cli.md): the characterization procedures of core/characterization run
# headless against a radar server through the sync client's device API, every run recorded.
add_executable(radar-characterize
  main.cpp
  characterizeoptions.cpp
  characterizerun.cpp
  handprompt.cpp
  recordedrun.cpp
  reportfiles.cpp
  runobserver.cpp
  runrecorder.cpp
  syncinstrument.cpp)
target_link_libraries(radar-characterize PRIVATE radar_characterization radar_recording radar_syncclient radar_clitools radar_core
  nlohmann_json::nlohmann_json Threads::Threads)
# --pdf needs Qt Gui (QPdfWriter). Only this program links it, and only where Qt is installed:
# without it radar-characterize still builds and refuses --pdf with one sentence.
if(NOT TARGET Qt6::Gui)
  find_package(Qt6 6.4 QUIET COMPONENTS Gui)
endif()
if(TARGET Qt6::Gui)
  target_sources(radar-characterize PRIVATE pdfreport.cpp pdfplot.cpp)
  target_link_libraries(radar-characterize PRIVATE Qt6::Gui)
  target_compile_definitions(radar-characterize PRIVATE RADAR_CHARACTERIZE_PDF)
  set_target_properties(radar-characterize PROPERTIES AUTOMOC OFF)
endif()
radar_set_warnings(radar-characterize)
install(TARGETS radar-characterize RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
