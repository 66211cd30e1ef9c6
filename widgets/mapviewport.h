#pragma once
// The map view's world <-> screen arithmetic, apart from painting so it is testable: a scale in
// pixels per metre and the world point at the widget's centre. World y points up (north),
// screen y down.

#include <QPointF>
#include <QRectF>
#include <QSizeF>

namespace radar::widgets {

class MapViewport {
public:
    static constexpr double kMinScale = 0.5;   // pixels per metre: 2 km across a 1000 px view
    static constexpr double kMaxScale = 2000;  // 0.5 mm per pixel: 100 px per 5 cm cell

    void setSize(const QSizeF &size) { m_size = size; }
    QSizeF size() const { return m_size; }
    double scale() const { return m_scale; }
    QPointF centre() const { return m_centre; }
    void setScale(double pixelsPerMetre);
    void centreOn(const QPointF &world) { m_centre = world; }

    QPointF toScreen(const QPointF &world) const;
    QPointF toWorld(const QPointF &screen) const;
    QRectF toScreen(const QRectF &world) const; // world rect (y up) to screen rect (y down)
    QRectF visibleWorld() const;

    // Zooms by `factor` keeping the world point under `screen` where it is.
    void zoomAt(const QPointF &screen, double factor);
    // Moves the view with the mouse: the world follows a drag of `screenDelta` pixels.
    void panBy(const QPointF &screenDelta);
    // The whole of `world` in view with `marginPx` pixels to spare on every side.
    void fit(const QRectF &world, double marginPx = 12);

private:
    QSizeF m_size{640, 480};
    double m_scale = 20;
    QPointF m_centre{0, 0};
};

} // namespace radar::widgets
