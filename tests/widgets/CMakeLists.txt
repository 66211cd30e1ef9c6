radar_add_test_suite(widgets_tests
  SOURCES
    qtenvironment.cpp
    colormap_test.cpp
    connectionmodel_test.cpp
    fielderrortext_test.cpp
    livedata_test.cpp
    mapcolors_test.cpp
    maptiles_test.cpp
    mapview_test.cpp
    mapviewport_test.cpp
    panels_test.cpp
    parametermodel_test.cpp
    plots_test.cpp
    presetstore_test.cpp
    tracestatistics_test.cpp
    waterfallbuffer_test.cpp
  LIBS radar_widgets Qt6::Test)
