#pragma once
// Maps for the map view's tests: a hall mapped with ideal profiles (the mapping tests' stand-in
// for the simulator), hand-made snapshots with known cells, and a source that counts requests.

#include "groundtruth.h"
#include "idealprofile.h"
#include "mapper.h"
#include "mapsource.h"

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace radar::widgets::test {

// A 14 m x 9 m hall with an inner wall; the sensor drives along it sweeping +-60 deg.
inline mapping::GroundTruth hall()
{
    mapping::GroundTruth t;
    const double c[5][2] = {{0, 0}, {14, 0}, {14, 9}, {0, 9}, {0, 0}};
    auto add = [&](double ax, double ay, double bx, double by) {
        mapping::Surface s;
        s.ax = ax;
        s.ay = ay;
        s.bx = bx;
        s.by = by;
        s.transmittanceDb = -30;
        t.push_back(s);
    };
    for (int i = 0; i < 4; ++i)
        add(c[i][0], c[i][1], c[i + 1][0], c[i + 1][1]);
    add(6, 4, 9, 4);
    return t;
}

inline mapping::SensorPose drivePose(int i, int n)
{
    const double t = double(i) / std::max(1, n - 1);
    const double sweep = 60 * std::sin(2 * std::numbers::pi * i / 40.0);
    // Out along the south side facing north, back along the north side facing south.
    if (t < 0.5)
        return {1.5 + 22 * t, 1.5, 0.3, 90 + sweep};
    return {12.5 - 22 * (t - 0.5), 7.5, 0.3, -90 + sweep};
}

// Maps `n` poses of the hall drive into `mapper`, from index `first`.
inline void mapHall(mapping::Mapper &mapper, int first, int count, int n)
{
    static mapping::IdealProfiler profiler(hall(), {});
    std::string error;
    for (int i = first; i < first + count; ++i)
        mapper.integrate(profiler.measure(drivePose(i, n)), error);
}

inline std::shared_ptr<mapping::Mapper> hallMapper(int n, mapping::Algorithm a = mapping::Algorithm::Radar)
{
    std::shared_ptr<mapping::Mapper> m = mapping::makeMapper(a, mapping::MappingParams{});
    mapHall(*m, 0, n, n);
    return m;
}

// A map of width x height cells at the origin cell (ox, oy), every cell unknown.
inline mapping::MapSnapshot blankSnapshot(int ox, int oy, int width, int height, int bins = 14)
{
    mapping::MapSnapshot s;
    s.algorithm = "radar";
    s.originX = ox;
    s.originY = oy;
    s.width = width;
    s.height = height;
    s.directionBins = bins;
    s.occupancy.assign(s.cells(), 0.5f);
    s.directions.assign(s.cells(), 0);
    s.normalX.assign(s.cells(), 0);
    s.normalY.assign(s.cells(), 0);
    s.aMax.assign(s.cells(), 0);
    s.pMin.assign(s.cells(), 0);
    s.version = 1;
    return s;
}

// Passes everything through to another source and counts the cell snapshots asked for.
class CountingSource : public MapSource {
public:
    explicit CountingSource(std::shared_ptr<MapSource> inner) : m_inner(std::move(inner)) {}
    std::uint64_t version() const override { return m_inner->version(); }
    mapping::MapChanges changesSince(std::uint64_t v) const override { return m_inner->changesSince(v); }
    mapping::MapSnapshot snapshot(unsigned layers, const mapping::CellBox &region) const override
    {
        if (!region.empty())
            ++snapshots;
        return m_inner->snapshot(layers, region);
    }
    mapping::MapSnapshot whole() const override { return m_inner->whole(); }
    std::vector<mapping::SensorPose> trajectory(std::size_t first) const override { return m_inner->trajectory(first); }

    mutable int snapshots = 0;

private:
    std::shared_ptr<MapSource> m_inner;
};

} // namespace radar::widgets::test
