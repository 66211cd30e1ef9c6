#pragma once
// Where the map's confident walls begin along the rays of one measurement (the focused
// algorithm, docs/mapping.md, step 4, "nothing behind a confident wall"). An echo's footprint
// spans several degrees of bearing; the part of it whose line of sight crosses a wall the map
// already holds is behind that wall and is not drawn. Rays are cast on demand, one per
// `stepRad` of bearing, and remembered for the rest of the measurement (several echoes of one
// profile look along the same rays).

#include "mapgrid.h"

#include <vector>

namespace radar::mapping {

class ShadowRays {
public:
    // A new measurement: sensor at (sx, sy), boresight `headingRad`, rays at multiples of
    // `stepRad` out to +-`spanRad` of it. A ray is blocked at the first cell above `limit`
    // (log-odds) on it or `widthCells` cells beside it, from `startM` on.
    void reset(double sx, double sy, double headingRad, double spanRad, double stepRad, double startM, float limit,
               int widthCells);
    // True when world point (x, y), at distance `d` from the sensor and offset `psi` from the
    // boresight, lies behind the first confident cell on the ray nearest `psi`: farther than it
    // by more than `marginM`, and more than `marginM` behind the line through it across its
    // normal (a ray that runs along a wall at a grazing angle, within a cell of it, and ends
    // in front of it, as at a corner, did not pass through it). A cell without a normal
    // blocks by distance alone. The ray is walked on demand up to `d - marginM`.
    // With `depthM` > 0, only points at most that far behind (behind the wall's line, or for a
    // cell without a normal farther along the ray) are: a surface well behind a brick wall
    // still answers through it, a footprint's spill lies just behind the wall.
    bool behind(const MapGrid &grid, double psi, double x, double y, double d, double marginM, double depthM = 0);

private:
    double m_sx = 0, m_sy = 0, m_heading = 0, m_step = 1, m_start = 0;
    float m_limit = 0;
    int m_half = 0, m_width = 1;
    struct Ray {
        float walked = 0;            // how far it was walked
        float block = 0;             // where it is blocked (kOpen: nowhere yet)
        float x = 0, y = 0, nx = 0, ny = 0; // the blocking cell's centre and unit normal
    };
    const Ray &walk(const MapGrid &grid, int k, double upToM);
    std::vector<Ray> m_rays;
};

} // namespace radar::mapping
