#pragma once
// Paints the map view from its model and viewport: the raster layers, the metric grid, normals,
// trail, targets, robot and cone, the scale bar and a legend of the visible layers. No state of
// its own; everything it draws is decided by MapViewModel and MapViewport.

#include "maplayer.h"
#include "maplegend.h"

#include <QCoreApplication>
#include <QPainter>

#include <vector>

namespace radar::widgets {

class MapViewModel;
class MapViewport;

class MapPainter {
    Q_DECLARE_TR_FUNCTIONS(radar::widgets::MapPainter)
public:
    MapPainter(QPainter &painter, const MapViewModel &model, const MapViewport &viewport);

    void paint();

    // The grid / scale bar step: 1, 2 or 5 times a power of ten metres, at least `minPx` apart.
    static double niceStep(double pixelsPerMetre, double minPx);
    static QString lengthText(double metres);
    // Cells per normal arrow at this scale (0: too far out to draw arrows).
    static int normalStep(double pixelsPerCell);

    struct LegendRow {
        MapLayer layer;
        QString text;
    };
    // The legend's rows for the visible layers, and where the legend goes in the view.
    static std::vector<LegendRow> legendRows(const MapViewModel &model, const MapViewport &view);
    static MapLegend::Layout legendLayout(const MapViewModel &model, const MapViewport &view, const QFont &viewFont);

private:
    void paintRaster();
    void paintGrid();
    void paintNormals();
    void paintTrail();
    void paintTargets();
    void paintRobot();
    void paintScaleBar();
    void paintLegend();

    QPainter &m_p;
    const MapViewModel &m_model;
    const MapViewport &m_view;
};

} // namespace radar::widgets
