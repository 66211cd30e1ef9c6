#pragma once
// The map view's state and logic, apart from painting: the source, the tile images, the layer
// switches, the robot, the trail and the targets, the cursor readout and the normals to draw.
// poll() pulls only what changed since the last poll: the changed tiles (each one snapshot of
// its cells) and the new poses.

#include "maplayer.h"
#include "maplegend.h"
#include "mapreadout.h"
#include "maptilecache.h"

#include <QLineF>
#include <QPointF>
#include <QRectF>

#include <cstdint>
#include <memory>
#include <vector>

namespace radar::widgets {

class MapSource;

class MapViewModel {
public:
    MapViewModel();
    ~MapViewModel();

    void setSource(std::shared_ptr<MapSource> source); // starts afresh; nullptr: no map
    MapSource *source() const { return m_source.get(); }

    // Pulls the changes since the last poll. True when anything that is drawn changed.
    bool poll();
    std::uint64_t shownVersion() const { return m_version; }
    std::size_t lastPollTiles() const { return m_lastTiles; } // tiles redrawn by the last poll
    const MapTileCache &tiles() const { return m_tiles; }

    bool hasMap() const { return !m_tiles.empty(); }
    QRectF mapRect() const;      // world rect of the map's cells (tile aligned)
    QRectF contentRect() const;  // the map with the trail and the robot

    void setLayerVisible(MapLayer layer, bool visible);
    bool isLayerVisible(MapLayer layer) const { return m_layers.testFlag(layer); }
    MapLayers layers() const { return m_layers; }
    // p_min and normals exist in the thesis algorithm's maps only.
    bool layerAvailable(MapLayer layer) const;

    // Open, folded, or by the view's size (MapLegend).
    void setLegendMode(MapLegend::Mode mode) { m_legendMode = mode; }
    MapLegend::Mode legendMode() const { return m_legendMode; }

    void setRobot(const MapRobot &robot) { m_robot = robot; }
    // The host's robot, or else the last integrated pose (its heading is the boresight).
    MapRobot robot() const;
    void setTargetRanges(std::vector<double> rangesM) { m_targetRanges = std::move(rangesM); }
    std::vector<QPointF> targetPoints() const; // world points along the robot's boresight
    const std::vector<QPointF> &trail() const { return m_trail; }
    std::size_t posesSeen() const { return m_posesSeen; }

    MapReadout readoutAt(const QPointF &world) const;
    // Normal arrows of occupied cells in `world`, one per `stepCells` x `stepCells` cells,
    // `lengthM` long; cached until the map or the request changes.
    const std::vector<QLineF> &normalArrows(const QRectF &world, int stepCells, double lengthM) const;

    static constexpr double kTrailStepM = 0.02; // trail points closer than this are merged

private:
    void pullTrajectory();

    std::shared_ptr<MapSource> m_source;
    MapTileCache m_tiles;
    std::uint64_t m_version = 0;
    std::size_t m_lastTiles = 0;
    MapLayers m_layers;
    MapLegend::Mode m_legendMode = MapLegend::Mode::Auto;
    MapRobot m_robot;
    mapping::SensorPose m_lastPose;
    bool m_havePose = false;
    std::vector<double> m_targetRanges;
    std::vector<QPointF> m_trail;
    std::size_t m_posesSeen = 0;

    struct ArrowKey {
        mapping::CellBox box;
        int step = 0;
        double length = 0;
        std::uint64_t version = ~0ull;
    };
    mutable ArrowKey m_arrowKey;
    mutable std::vector<QLineF> m_arrows;
};

} // namespace radar::widgets
