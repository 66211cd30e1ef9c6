#pragma once
// Helpers for the mapping tests: small ground truths and drives mapped with ideal profiles.

#include "groundtruth.h"
#include "idealprofile.h"
#include "mapper.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace radar::mapping::test {

inline Surface wall(double ax, double ay, double bx, double by, double transmittanceDb = -8.347)
{
    Surface s;
    s.ax = ax;
    s.ay = ay;
    s.bx = bx;
    s.by = by;
    s.transmittanceDb = transmittanceDb;
    s.reflectivityDb = -0.558;
    return s;
}

// A map of w x h cells of `resolution` metres, column 0 / row 0 at world cell (originX, originY),
// every cell seen (one direction) at probability p.
inline MapSnapshot seenMap(double resolution, int originX, int originY, int w, int h, float p)
{
    MapSnapshot s;
    s.resolution = resolution;
    s.originX = originX;
    s.originY = originY;
    s.width = w;
    s.height = h;
    s.occupancy.assign(s.cells(), p);
    s.directions.assign(s.cells(), 1);
    return s;
}

// Poses from (x0, y0) to (x1, y1) in `n` steps with a fixed heading.
inline std::vector<SensorPose> straightDrive(double x0, double y0, double x1, double y1, double headingDeg, int n)
{
    std::vector<SensorPose> out;
    for (int i = 0; i < n; ++i) {
        const double t = n > 1 ? double(i) / (n - 1) : 0.0;
        out.push_back({x0 + t * (x1 - x0), y0 + t * (y1 - y0), 1.0, headingDeg});
    }
    return out;
}

inline void mapDrive(Mapper &mapper, IdealProfiler &profiler, const std::vector<SensorPose> &drive)
{
    std::string error;
    for (const SensorPose &p : drive)
        ASSERT_TRUE(mapper.integrate(profiler.measure(p), error)) << error;
}

// Occupancy of the cell holding world point (x, y); 0.5 and unobserved outside the grid.
inline float occupancyAt(const MapSnapshot &s, double x, double y, bool *observed = nullptr)
{
    const int col = int(std::floor(x / s.resolution)) - s.originX;
    const int row = int(std::floor(y / s.resolution)) - s.originY;
    if (col < 0 || row < 0 || col >= s.width || row >= s.height) {
        if (observed)
            *observed = false;
        return 0.5f;
    }
    if (observed)
        *observed = s.observed(s.index(col, row));
    return s.occupancy[s.index(col, row)];
}

} // namespace radar::mapping::test
