# radar_characterization: the characterization procedures (thesis 6.1-6.2) as state machines
# over an Instrument interface, their analyses and reports. No Qt, no network: the CLI drives
# it with the sync client, the workbench's wizards with the Qt client.
add_library(radar_characterization STATIC
  beamanalysis.cpp
  beamprocedure.cpp
  instrument.cpp
  lobeanalysis.cpp
  materialsanalysis.cpp
  materialsprocedure.cpp
  materialsrule.cpp
  procedure.cpp
  procedureparams.cpp
  rangeanalysis.cpp
  rangeprocedure.cpp
  reportjson.cpp
  spectrumreading.cpp
  stepannotation.cpp
  visibilityanalysis.cpp
  visibilityprocedure.cpp
)
add_library(radar::characterization ALIAS radar_characterization)
target_include_directories(radar_characterization PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radar_characterization
  PUBLIC radar_core nlohmann_json::nlohmann_json
  PRIVATE Eigen3::Eigen)
radar_set_warnings(radar_characterization)
