#include "mapviewmodel.h"

#include "mapsource.h"
#include "mapwriter.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

namespace radar::widgets {

using mapping::CellBox;
using mapping::MapChanges;
using mapping::MapSnapshot;
using L = mapping::Mapper::SnapshotLayers;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

int cellOf(double metres, double res) { return static_cast<int>(std::floor(metres / res)); }

} // namespace

MapViewModel::MapViewModel()
    : m_layers(MapLayer::Occupancy | MapLayer::Trajectory | MapLayer::Robot | MapLayer::Targets | MapLayer::Grid
               | MapLayer::Normals)
{
}

MapViewModel::~MapViewModel() = default;

void MapViewModel::setSource(std::shared_ptr<MapSource> source)
{
    m_source = std::move(source);
    m_tiles.clear();
    m_version = 0;
    m_lastTiles = 0;
    m_pending.clear();
    m_pendingKeys.clear();
    m_trail.clear();
    m_posesSeen = 0;
    m_havePose = false;
    m_arrowKey = {};
    m_arrows.clear();
}

bool MapViewModel::poll(const PollBudget &budget)
{
    m_lastTiles = 0;
    if (!m_source)
        return false;
    bool changed = false;
    if (m_source->version() != m_version) {
        const MapChanges c = m_source->changesSince(m_version);
        if (!c.bounds.empty()) {
            // The resolution never changes within one map: ask for it (no cells) only once.
            const double res = m_tiles.empty() ? m_source->snapshot(0, {}).resolution : m_tiles.resolution();
            m_tiles.setBounds(c.bounds, res);
        }
        for (const CellBox &tile : c.tiles)
            if (m_pendingKeys.insert({tile.x0, tile.y0}).second)
                m_pending.push_back(tile);
        m_version = c.version;
        pullTrajectory();
        changed = true;
    }
    return drawPending(budget) || changed;
}

bool MapViewModel::drawPending(const PollBudget &budget)
{
    // Chunks of tiles, each chunk one call (one lock of a live engine), until the budget is
    // spent; the oldest changes first, so no tile waits for more than a few refreshes.
    constexpr std::size_t kChunk = 16;
    const auto start = std::chrono::steady_clock::now();
    while (!m_pending.empty() && m_lastTiles < budget.maxTiles) {
        const std::size_t n = std::min({kChunk, m_pending.size(), budget.maxTiles - m_lastTiles});
        const std::vector<CellBox> chunk(m_pending.begin(), m_pending.begin() + static_cast<std::ptrdiff_t>(n));
        m_pending.erase(m_pending.begin(), m_pending.begin() + static_cast<std::ptrdiff_t>(n));
        for (const CellBox &t : chunk)
            m_pendingKeys.erase({t.x0, t.y0});
        const std::vector<MapSnapshot> cells = m_source->snapshots(L::Occupancy | L::Directions | L::Bounds, chunk);
        for (std::size_t i = 0; i < cells.size(); ++i)
            m_tiles.drawTile(cells[i], chunk[i]);
        m_lastTiles += cells.size();
        if (std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() >= budget.maxMs)
            break;
    }
    return m_lastTiles > 0;
}

void MapViewModel::pullTrajectory()
{
    const std::vector<mapping::SensorPose> poses = m_source->trajectory(m_posesSeen);
    m_posesSeen += poses.size();
    for (const auto &p : poses) {
        const QPointF q(p.x, p.y);
        if (m_trail.empty() || std::hypot(q.x() - m_trail.back().x(), q.y() - m_trail.back().y()) >= kTrailStepM)
            m_trail.push_back(q);
    }
    if (!poses.empty()) {
        m_lastPose = poses.back();
        m_havePose = true;
        // The newest pose always ends the trail, so it meets the robot.
        if (m_trail.back() != QPointF(m_lastPose.x, m_lastPose.y))
            m_trail.push_back({m_lastPose.x, m_lastPose.y});
    }
}

QRectF MapViewModel::mapRect() const { return m_tiles.worldRect(); }

QRectF MapViewModel::contentRect() const
{
    QRectF r = mapRect();
    const MapRobot rb = robot();
    if (rb.valid) {
        const QRectF at(rb.x - 0.5, rb.y - 0.5, 1, 1);
        r = r.isNull() ? at : r.united(at);
    }
    return r;
}

void MapViewModel::setLayerVisible(MapLayer layer, bool visible) { m_layers.setFlag(layer, visible); }

bool MapViewModel::layerAvailable(MapLayer layer) const
{
    if (layer == MapLayer::PMin || layer == MapLayer::Normals)
        return !hasMap() || m_tiles.hasPMin();
    return true;
}

MapRobot MapViewModel::robot() const
{
    if (m_robot.valid || !m_havePose)
        return m_robot;
    MapRobot r;
    r.valid = true;
    r.x = m_lastPose.x;
    r.y = m_lastPose.y;
    r.headingDeg = r.beamHeadingDeg = m_lastPose.headingDeg;
    return r;
}

std::vector<QPointF> MapViewModel::targetPoints() const
{
    std::vector<QPointF> out;
    const MapRobot r = robot();
    if (!r.valid)
        return out;
    const double c = std::cos(r.beamHeadingDeg * kDeg), s = std::sin(r.beamHeadingDeg * kDeg);
    for (double range : m_targetRanges)
        if (std::isfinite(range) && range >= 0)
            out.emplace_back(r.x + range * c, r.y + range * s);
    return out;
}

MapReadout MapViewModel::readoutAt(const QPointF &world) const
{
    MapReadout r;
    r.x = world.x();
    r.y = world.y();
    if (!m_source || !hasMap() || !std::isfinite(r.x) || !std::isfinite(r.y))
        return r;
    const double res = m_tiles.resolution();
    r.cellX = cellOf(r.x, res);
    r.cellY = cellOf(r.y, res);
    const MapSnapshot s = m_source->snapshot(L::Occupancy | L::Directions | L::Normals | L::Bounds,
                                             {r.cellX, r.cellY, r.cellX, r.cellY});
    if (s.cells() != 1 || s.occupancy.empty())
        return r;
    r.valid = true;
    r.observed = s.observed(0);
    r.occupancy = s.occupancy[0];
    r.scanned = s.directions.empty() ? 0 : s.directions[0];
    r.directionBins = s.directionBins;
    r.hasPMin = !s.pMin.empty();
    r.pMin = r.hasPMin ? s.pMin[0] : 0;
    r.hasNormal = !s.normalX.empty() && (s.normalX[0] != 0 || s.normalY[0] != 0);
    if (r.hasNormal) {
        r.normalDeg = std::atan2(double(s.normalY[0]), double(s.normalX[0])) / kDeg;
        if (r.normalDeg < 0)
            r.normalDeg += 360;
    }
    return r;
}

const std::vector<QLineF> &MapViewModel::normalArrows(const QRectF &world, int step, double lengthM) const
{
    if (!m_source || !hasMap() || step < 1) {
        m_arrows.clear();
        return m_arrows;
    }
    const double res = m_tiles.resolution();
    // Snap the box to the step so that panning does not make the arrows jump between cells.
    auto snap = [step](int c) { return c >= 0 ? c / step * step : -((-c + step - 1) / step) * step; };
    const CellBox box{snap(cellOf(world.left(), res)), snap(cellOf(world.top(), res)),
                      cellOf(world.right(), res), cellOf(world.bottom(), res)};
    const ArrowKey &k = m_arrowKey;
    if (k.version == m_version && k.step == step && k.length == lengthM && k.box.x0 == box.x0 && k.box.y0 == box.y0
        && k.box.x1 == box.x1 && k.box.y1 == box.y1)
        return m_arrows;
    m_arrowKey = {box, step, lengthM, m_version};
    m_arrows.clear();
    const MapSnapshot s = m_source->snapshot(L::Occupancy | L::Normals, box);
    if (s.normalX.empty() || s.occupancy.empty())
        return m_arrows;
    const int c0 = snap(s.originX) - s.originX, r0 = snap(s.originY) - s.originY;
    for (int row = std::max(0, r0 < 0 ? r0 + step : r0); row < s.height; row += step)
        for (int col = std::max(0, c0 < 0 ? c0 + step : c0); col < s.width; col += step) {
            const std::size_t i = s.index(col, row);
            if (!(s.occupancy[i] > mapping::kOccupiedThresh) || (s.normalX[i] == 0 && s.normalY[i] == 0))
                continue;
            const double x = s.cellCentreX(col), y = s.cellCentreY(row);
            m_arrows.emplace_back(x, y, x + lengthM * s.normalX[i], y + lengthM * s.normalY[i]);
        }
    return m_arrows;
}

} // namespace radar::widgets
