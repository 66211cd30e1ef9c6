#include "snapshotsource.h"

#include <algorithm>

namespace radar::widgets {

using mapping::CellBox;
using mapping::MapChanges;
using mapping::MapSnapshot;

namespace {

int floorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

} // namespace

SnapshotSource::SnapshotSource(std::shared_ptr<const MapSnapshot> snapshot)
    : m_snapshot(snapshot ? std::move(snapshot) : std::make_shared<const MapSnapshot>())
{
}

MapChanges SnapshotSource::changesSince(std::uint64_t version) const
{
    MapChanges c;
    c.version = 1;
    c.tileCells = kTileCells;
    const MapSnapshot &s = *m_snapshot;
    if (s.cells() == 0)
        return c;
    // The view's tiles are aligned as the engine's; the snapshot's own edge need not be.
    const int tx0 = floorDiv(s.originX, kTileCells), ty0 = floorDiv(s.originY, kTileCells);
    const int tx1 = floorDiv(s.originX + s.width - 1, kTileCells), ty1 = floorDiv(s.originY + s.height - 1, kTileCells);
    c.bounds = {tx0 * kTileCells, ty0 * kTileCells, (tx1 + 1) * kTileCells - 1, (ty1 + 1) * kTileCells - 1};
    if (version >= 1)
        return c;
    for (int ty = ty0; ty <= ty1; ++ty)
        for (int tx = tx0; tx <= tx1; ++tx)
            c.tiles.push_back({tx * kTileCells, ty * kTileCells, (tx + 1) * kTileCells - 1, (ty + 1) * kTileCells - 1});
    return c;
}

MapSnapshot SnapshotSource::snapshot(unsigned layers, const CellBox &region) const
{
    const MapSnapshot &s = *m_snapshot;
    MapSnapshot out;
    out.algorithm = s.algorithm;
    out.resolution = s.resolution;
    out.directionBins = s.directionBins;
    out.measurements = s.measurements;
    out.version = 1;
    const int x0 = std::max(region.x0, s.originX), y0 = std::max(region.y0, s.originY);
    const int x1 = std::min(region.x1, s.originX + s.width - 1), y1 = std::min(region.y1, s.originY + s.height - 1);
    if (x1 < x0 || y1 < y0)
        return out;
    out.originX = x0;
    out.originY = y0;
    out.width = x1 - x0 + 1;
    out.height = y1 - y0 + 1;
    auto copy = [&](const auto &src, auto &dst) {
        if (src.size() != s.cells())
            return;
        dst.resize(out.cells());
        for (int row = 0; row < out.height; ++row)
            std::copy_n(src.begin() + static_cast<std::ptrdiff_t>(s.index(x0 - s.originX, y0 - s.originY + row)),
                        out.width, dst.begin() + static_cast<std::ptrdiff_t>(out.index(0, row)));
    };
    using L = mapping::Mapper::SnapshotLayers;
    if (layers & L::Occupancy)
        copy(s.occupancy, out.occupancy);
    if (layers & L::Directions)
        copy(s.directions, out.directions);
    if (layers & L::Normals) {
        copy(s.normalX, out.normalX);
        copy(s.normalY, out.normalY);
        copy(s.aMax, out.aMax);
    }
    if (layers & L::Bounds)
        copy(s.pMin, out.pMin);
    if (layers & L::Trajectory)
        out.trajectory = s.trajectory;
    return out;
}

std::vector<mapping::SensorPose> SnapshotSource::trajectory(std::size_t first) const
{
    const auto &t = m_snapshot->trajectory;
    if (first >= t.size())
        return {};
    return {t.begin() + static_cast<std::ptrdiff_t>(first), t.end()};
}

} // namespace radar::widgets
