#pragma once
// The live map view: the mapping engine's grid coloured through lookup tables into per-layer
// images that are updated tile by tile (only the tiles the engine reports as changed), and
// repainted on a ~60 Hz timer only when something changed. Wheel zooms around the cursor,
// dragging pans, F fits the map, double-click toggles following the robot; metric grid, scale
// bar, legend and a cursor readout (x, y, p(O), p_min, normal, scanned directions).
//
// How a host feeds it:
//   auto *view = new MapView(parent);
//   view->setMapper(mapper);          // std::shared_ptr<const mapping::Mapper>; may integrate
//                                     // in a worker thread meanwhile (the view only reads, on
//                                     // its own timer, through the Mapper's lock)
//   view->setRobot(robot);            // per frame or per paint: pose, boresight, beam width
//   view->setTargetRanges(ranges);    // the last frame's targets, metres along the boresight
//   view->setLayerVisible(MapLayer::Normals, true);
//   view->setMapper(newMapper);       // on reset / re-map: the view starts afresh
// or, for a finished map: view->setSnapshot(std::make_shared<const mapping::MapSnapshot>(s)).
// The view polls by itself every 16 ms (setAutoRefresh(false) and call refresh() from the
// host's own 60 Hz timer instead, if preferred). The trajectory comes from the engine.
// Exports: exportViewPng (what is on screen), exportRosMap / exportColourPng (radar-map's files).

#include "maplayer.h"
#include "maplegend.h"
#include "mapreadout.h"

#include <QTimer>
#include <QWidget>

#include <memory>
#include <vector>

namespace radar::mapping {
class Mapper;
struct MapSnapshot;
} // namespace radar::mapping

namespace radar::widgets {

class MapSource;
class MapViewModel;
struct PollBudget;
class MapViewport;

class MapView : public QWidget {
    Q_OBJECT
public:
    explicit MapView(QWidget *parent = nullptr);
    ~MapView() override;

    void setMapper(std::shared_ptr<const mapping::Mapper> mapper); // nullptr: empty view
    void setSnapshot(std::shared_ptr<const mapping::MapSnapshot> snapshot);
    void setSource(std::shared_ptr<MapSource> source);
    void clear(); // no map (keeps layers and zoom)

    void setRobot(const MapRobot &robot);
    void setTargetRanges(const std::vector<double> &rangesM);

    void setLayerVisible(MapLayer layer, bool visible);
    bool isLayerVisible(MapLayer layer) const;
    MapLayers layers() const;
    static QString layerName(MapLayer layer); // translated

    // The legend's place in the view now: its button, and the whole legend (open or folded).
    MapLegend::Layout legendLayout() const;

    void setFollowRobot(bool follow);
    bool followRobot() const { return m_follow; }
    // True once the user zoomed or panned; until then (and again after fitToMap()) the view
    // fits the growing map.
    bool userMovedView() const { return m_userView; }
    void setAutoRefresh(bool on);

    // Readout at a widget position (invalid outside the map) and as one translated line.
    MapReadout readoutAt(const QPointF &pos) const;
    QString readoutText(const MapReadout &r) const;

    // Writes what is on screen as a PNG. On failure returns false and `error` says why.
    bool exportViewPng(const QString &path, QString *error = nullptr);
    // radar-map's outputs from the whole current map: PREFIX.yaml + PREFIX.pgm, and the colour PNG.
    bool exportRosMap(const QString &prefix, QString *error = nullptr) const;
    bool exportColourPng(const QString &path, QString *error = nullptr) const;

    MapViewModel &model() { return *m_model; }
    MapViewport &viewport() { return *m_viewport; }
    std::uint64_t paintCount() const { return m_paints; }
    QSize sizeHint() const override { return {640, 480}; }

public slots:
    void refresh();   // pulls changed tiles (a refresh's budget of them); repaints only if something changed
    void fitToMap();  // the whole map in view
    void resetView() { fitToMap(); }

signals:
    void readoutChanged(const QString &text);
    void followRobotChanged(bool follow);
    void layersChanged(radar::widgets::MapLayers layers);

protected:
    void paintEvent(QPaintEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void leaveEvent(QEvent *event) override;

private:
    void refreshWithin(const PollBudget &budget);
    void updateReadout();
    void viewChanged();

    std::unique_ptr<MapViewModel> m_model;
    std::unique_ptr<MapViewport> m_viewport;
    QTimer m_timer;
    bool m_follow = false;
    bool m_fitted = false; // fit once when the first map content arrives
    bool m_userView = false; // the user zoomed or panned: the map no longer fits itself
    QRectF m_fittedRect;     // the content the view was last fitted to
    bool m_dirty = true;
    bool m_dragging = false;
    QPointF m_dragLast;
    QPointF m_mouse{-1, -1};
    std::uint64_t m_paints = 0;
};

} // namespace radar::widgets
