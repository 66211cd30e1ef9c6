# radar_widgets: reusable Qt widgets of the workbench (QCustomPlot plots, waterfall, parameter,
# connection, devices and recording panels) and the logic behind them, testable without pixels.
add_library(radar_widgets STATIC
  colormap.cpp
  ifplot.cpp
  plotbase.cpp
  profilemath.cpp
  profileplot.cpp
  profileview.cpp
  waterfallview.cpp
  waterfallwidget.cpp
  connectionmodel.cpp
  connectionpanel.cpp
  devicespanel.cpp
  fielderrortext.cpp
  flowlayout.cpp
  livedata.cpp
  mapcolors.cpp
  maplegend.cpp
  mappainter.cpp
  maptilecache.cpp
  mapview.cpp
  mapviewmodel.cpp
  mapviewport.cpp
  snapshotsource.cpp
  steadylabel.cpp
  parametermodel.cpp
  parameterpanel.cpp
  presetstore.cpp
  recordingpanel.cpp
  tracestatistics.cpp
  waterfallbuffer.cpp
)
add_library(radar::widgets ALIAS radar_widgets)
target_include_directories(radar_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radar_widgets
  PUBLIC radar_core radar_mapping Qt6::Core Qt6::Gui Qt6::Widgets QCustomPlotQt6::QCustomPlotQt6
  PRIVATE nlohmann_json::nlohmann_json)
radar_set_warnings(radar_widgets)
