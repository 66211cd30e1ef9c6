#pragma once
// The map view's state and logic, apart from painting: the source, the tile images, the layer
// switches, the robot, the trail and the targets, the cursor readout and the normals to draw.
// poll() pulls only what changed since the last poll: the changed tiles (their cells copied in
// one call per chunk) and the new poses. A budget bounds the tiles one poll redraws, so a
// drive mapped faster than the display can follow costs each refresh a few milliseconds; the
// tiles left over are redrawn, oldest first, by the next polls.

#include "maplayer.h"
#include "maplegend.h"
#include "mapreadout.h"
#include "maptilecache.h"

#include <QLineF>
#include <QPointF>
#include <QRectF>

#include <cstdint>
#include <deque>
#include <limits>
#include <set>
#include <memory>
#include <vector>

namespace radar::widgets {

class MapSource;

struct PollBudget {
    std::size_t maxTiles = SIZE_MAX;
    double maxMs = std::numeric_limits<double>::infinity(); // checked after each chunk of tiles
};

class MapViewModel {
public:
    MapViewModel();
    ~MapViewModel();

    void setSource(std::shared_ptr<MapSource> source); // starts afresh; nullptr: no map
    MapSource *source() const { return m_source.get(); }

    // Pulls the changes since the last poll and redraws changed tiles within `budget`. True
    // when anything that is drawn changed.
    bool poll(const PollBudget &budget = {});
    std::size_t pendingTiles() const { return m_pending.size(); } // changed, not redrawn yet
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
    bool drawPending(const PollBudget &budget);

    std::shared_ptr<MapSource> m_source;
    MapTileCache m_tiles;
    std::uint64_t m_version = 0;
    std::size_t m_lastTiles = 0;
    std::deque<mapping::CellBox> m_pending;        // changed tiles in the order they changed
    std::set<std::pair<int, int>> m_pendingKeys;   // their first cells, so a tile waits once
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
