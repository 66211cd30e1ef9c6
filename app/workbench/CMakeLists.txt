# radar-workbench: the main window, docks and wiring (radar_workbench_lib, shared with the
# tests) and the program with its translations.
if(NOT TARGET radar_client OR NOT TARGET radar_driver)
  message(STATUS "radar-workbench: waiting for radar_client and radar_driver (driver/)")
  return()
endif()

add_library(radar_workbench_lib STATIC
  aboutdialog.cpp
  benchmark.cpp
  mainwindow.cpp
  mainwindowmenus.cpp
  mainwindowviews.cpp
  mapdock.cpp
  mapfeeder.cpp
  mapparamsdialog.cpp
  options.cpp
  poseagepoller.cpp
  posehealth.cpp
  rangecalibrationcontrol.cpp
  recording.cpp
  replaycontroller.cpp
  replaypanel.cpp
  session.cpp
  statusindicators.cpp
  tokenprompt.cpp
)
target_include_directories(radar_workbench_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radar_workbench_lib
  PUBLIC radar_widgets radar_client radar_driver radar_recording radar_mapinputs radar_mapping radar_wizards Qt6::Widgets
  PRIVATE PkgConfig::FFTW3F nlohmann_json::nlohmann_json)
target_compile_definitions(radar_workbench_lib PRIVATE RADAR_WORKBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
radar_set_warnings(radar_workbench_lib)

add_executable(radar-workbench main.cpp)
target_link_libraries(radar-workbench PRIVATE radar_workbench_lib)
radar_set_warnings(radar-workbench)

# English source strings; Czech complete. `cmake --build . --target radar-workbench_lupdate` is
# not used: run `/usr/lib/qt6/bin/lupdate -locations none -no-obsolete widgets app/workbench
# driver/client -ts translations/workbench_cs.ts` from the top (the client's messages are shown too).
set(RADAR_TS_FILES ${PROJECT_SOURCE_DIR}/translations/workbench_cs.ts)
qt6_add_lrelease(radar-workbench TS_FILES ${RADAR_TS_FILES} QM_FILES_OUTPUT_VARIABLE RADAR_QM_FILES)
qt_add_resources(radar-workbench "workbench_translations" PREFIX "/i18n" BASE ${CMAKE_CURRENT_BINARY_DIR} FILES ${RADAR_QM_FILES})
qt_add_resources(radar-workbench "workbench_resources" PREFIX "/" BASE ${PROJECT_SOURCE_DIR}/resources
  FILES ${PROJECT_SOURCE_DIR}/resources/icons/radar-workbench.svg)
install(TARGETS radar-workbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT gui)
