radar_add_test_suite(widgets_tests
  SOURCES
    colormap_test.cpp
    connectionmodel_test.cpp
    fielderrortext_test.cpp
    flowlayout_test.cpp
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
  LIBS radar_widgets radar_test_qtsupport Qt6::Test)
