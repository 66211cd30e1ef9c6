#include "mapper.h"

#include "focusedmapper.h"
#include "logoddsmapper.h"
#include "numbertext.h"
#include "radarmapper.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <thread>

namespace radar::mapping {

std::optional<Algorithm> parseAlgorithm(std::string_view name)
{
    if (name == "radar")
        return Algorithm::Radar;
    if (name == "logodds")
        return Algorithm::LogOdds;
    if (name == "focused")
        return Algorithm::Focused;
    return std::nullopt;
}

std::string_view toString(Algorithm a)
{
    switch (a) {
    case Algorithm::Radar: return "radar";
    case Algorithm::LogOdds: return "logodds";
    case Algorithm::Focused: return "focused";
    }
    return "radar";
}

Mapper::Mapper(const MappingParams &params, unsigned gridLayers, float initialOccupancy)
    : m_params(params), m_grid(params.resolutionM, params.tileCells, gridLayers, initialOccupancy),
      m_interpreter(params, gridLayers != MapGrid::All), m_tiles(m_grid.tileCells())
{
}

std::size_t Mapper::cellCount() const
{
    const ReadLock lock(*this);
    return m_grid.cellCount();
}

bool Mapper::integrate(const Measurement &m, std::string &error)
{
    const SensorPose &p = m.pose;
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.headingDeg)
        || std::abs(p.x) > 1e6 || std::abs(p.y) > 1e6) {
        error = "measurement pose must be finite x, y and heading within 1000 km of the origin";
        return false;
    }
    if (!(m.binM > 0) || !std::isfinite(m.binM)) {
        error = "measurement bin size must be a positive number of metres";
        return false;
    }
    for (std::size_t i = 0; i < m.db.size(); ++i)
        if (!std::isfinite(m.db[i])) {
            error = "measurement value at bin " + std::to_string(i) + " is not a finite dB value";
            return false;
        }
    // Up to the cell updates only this thread (the one writer) touches what is read here, so
    // it runs without the lock: readers wait only for the updates themselves.
    m_interpreter.interpret(m.db, m.binM);
    BeamShape beam;
    beam.sx = p.x;
    beam.sy = p.y;
    beam.headingRad = std::remainder(p.headingDeg, 360.0) * std::numbers::pi / 180.0;
    beam.halfWidthRad = m_params.beamWidthDeg * std::numbers::pi / 360.0;
    beam.rEnd = m_interpreter.rEnd();
    beam.exactArc = m_params.exactArc;
    CellBox box = coverage(beam);
    // The sensor's own cell too, so the map always covers the trajectory.
    const int sx = m_grid.worldCell(p.x), sy = m_grid.worldCell(p.y);
    box = {std::min(box.x0, sx), std::min(box.y0, sy), std::max(box.x1, sx), std::max(box.y1, sy)};
    const double mb = double(m_grid.cellsAfterGrowth(box)) * m_grid.bytesPerCell() / 1.0e6;
    if (mb > m_params.maxMapMB) {
        error = formatText("measurement at (%.1f, %.1f) m would grow the map to %.0f MB; the limit (maxMapMB) is %.0f MB",
                           p.x, p.y, mb, m_params.maxMapMB);
        return false;
    }
    // Growing copies the whole map (tens of milliseconds for a hall): the copy is made here,
    // while readers go on reading the old arrays, and only swapped in under the lock. The old
    // arrays are freed after the lock is released (grown is destroyed after lock).
    std::optional<MapGrid> grown;
    if (!m_grid.covers(box))
        grown = m_grid.grownTo(box);
    letWaitingReadersFirst();
    std::lock_guard lock(m_mutex);
    if (grown)
        std::swap(m_grid, *grown);
    m_tiles.follow(m_grid);
    if (m_interpreter.entries() > 0) {
        prepare(m);
        update(m_interpreter, beam);
    }
    m_tiles.mark(box, m_version.load() + 1);
    m_trajectory.push_back(p);
    ++m_count;
    ++m_version;
    return true;
}

// A writer integrating back to back would take the free mutex again before a woken reader
// runs (std::mutex is not fair), and a live view could wait for seconds. So the readers waiting
// now go first - only those: readers arriving meanwhile do not hold the writer up for ever.
void Mapper::letWaitingReadersFirst() const
{
    const int waiting = m_readersWaiting.load(std::memory_order_acquire);
    if (waiting == 0)
        return;
    const std::uint64_t served = m_readsServed.load(std::memory_order_acquire);
    while (m_readsServed.load(std::memory_order_acquire) - served < std::uint64_t(waiting)
           && m_readersWaiting.load(std::memory_order_acquire) > 0)
        std::this_thread::yield();
}

Mapper::ReadLock::ReadLock(const Mapper &m)
    : m_mapper(m)
{
    m.m_readersWaiting.fetch_add(1, std::memory_order_acq_rel);
    m.m_mutex.lock();
    m.m_readersWaiting.fetch_sub(1, std::memory_order_acq_rel);
    m.m_readsServed.fetch_add(1, std::memory_order_acq_rel);
}

Mapper::ReadLock::~ReadLock() { m_mapper.m_mutex.unlock(); }

MapChanges Mapper::changesSince(std::uint64_t version) const
{
    const ReadLock lock(*this);
    return m_tiles.since(version, m_version.load());
}

std::vector<SensorPose> Mapper::trajectory(std::size_t first) const
{
    const ReadLock lock(*this);
    if (first >= m_trajectory.size())
        return {};
    return {m_trajectory.begin() + static_cast<std::ptrdiff_t>(first), m_trajectory.end()};
}

MapSnapshot Mapper::snapshot(unsigned layers) const
{
    const ReadLock lock(*this);
    const CellBox all{m_grid.originX(), m_grid.originY(), m_grid.originX() + m_grid.width() - 1,
                      m_grid.originY() + m_grid.height() - 1};
    return snapshotLocked(layers, all);
}

MapSnapshot Mapper::snapshot(unsigned layers, const CellBox &region) const
{
    const ReadLock lock(*this);
    return snapshotLocked(layers, region);
}

std::vector<MapSnapshot> Mapper::snapshots(unsigned layers, const std::vector<CellBox> &regions) const
{
    const ReadLock lock(*this);
    std::vector<MapSnapshot> out;
    out.reserve(regions.size());
    for (const CellBox &r : regions)
        out.push_back(snapshotLocked(layers, r));
    return out;
}

MapSnapshot Mapper::snapshotLocked(unsigned layers, const CellBox &region) const
{
    MapSnapshot s;
    s.algorithm = std::string(toString(algorithm()));
    s.resolution = m_grid.resolution();
    const int x0 = std::max(region.x0, m_grid.originX()), y0 = std::max(region.y0, m_grid.originY());
    const int x1 = std::min(region.x1, m_grid.originX() + m_grid.width() - 1);
    const int y1 = std::min(region.y1, m_grid.originY() + m_grid.height() - 1);
    s.originX = x0;
    s.originY = y0;
    s.width = std::max(0, x1 - x0 + 1);
    s.height = std::max(0, y1 - y0 + 1);
    if (s.width == 0 || s.height == 0)
        s.width = s.height = 0;
    s.directionBins = algorithm() == Algorithm::Radar ? m_params.directionBins() : 1;
    s.measurements = m_count.load();
    s.version = m_version.load();
    if (layers & Trajectory)
        s.trajectory = m_trajectory;
    if (s.cells() > 0)
        fillLayers(s, layers);
    return s;
}

std::unique_ptr<Mapper> makeMapper(Algorithm algorithm, const MappingParams &params)
{
    if (std::string e = validate(params); !e.empty())
        throw std::invalid_argument(e);
    if (algorithm == Algorithm::Radar)
        return std::make_unique<RadarMapper>(params);
    if (algorithm == Algorithm::Focused)
        return std::make_unique<FocusedMapper>(params);
    return std::make_unique<LogOddsMapper>(params);
}

} // namespace radar::mapping
