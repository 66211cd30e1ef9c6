# radar_wizards: the characterization wizards (beam, range, materials, visibility) over the Qt
# client's Instrument, with their plots (QCustomPlot, Qt Charts), PDF/JSON/CSV export and the
# run's recording. The workbench links it and adds the Characterize menu.
find_package(Qt6 REQUIRED COMPONENTS Charts)

add_library(radar_wizards STATIC
  characterizemenu.cpp
  characterizewizard.cpp
  chartbuilders.cpp
  checkmodel.cpp
  checkpage.cpp
  intropage.cpp
  parametersmodel.cpp
  parameterspage.cpp
  pdfpageflow.cpp
  plotbuilders.cpp
  procedurekind.cpp
  procedurerunner.cpp
  reportpdf.cpp
  reportsummary.cpp
  resultspage.cpp
  runcontrols.cpp
  runpage.cpp
  runrecording.cpp
  setupdiagram.cpp
  wizardcontext.cpp
)
target_include_directories(radar_wizards PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radar_wizards
  PUBLIC radar_client radar_characterization radar_recording Qt6::Widgets Qt6::Charts QCustomPlotQt6::QCustomPlotQt6
  PRIVATE nlohmann_json::nlohmann_json)
# The scenes the built-in simulator loads for each procedure.
qt_add_resources(radar_wizards "wizard_scenes" PREFIX "/scenes" BASE ${PROJECT_SOURCE_DIR}/resources/scenes
  FILES ${PROJECT_SOURCE_DIR}/resources/scenes/beam-roof.json ${PROJECT_SOURCE_DIR}/resources/scenes/range-rail.json
        ${PROJECT_SOURCE_DIR}/resources/scenes/materials-bench.json ${PROJECT_SOURCE_DIR}/resources/scenes/visibility-pane.json)
radar_set_warnings(radar_wizards)
