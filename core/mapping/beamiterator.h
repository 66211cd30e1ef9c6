#pragma once
// Cell iteration (thesis 5.5.1). The thesis iterates, for each interpolated range r, the cells
// on the straight line that approximates the beam's arc at r with the least squared distance:
// the line perpendicular to the boresight at distance r sin(h)/h (h = half beam width),
// spanning the arc's lateral extent +-r sin(h). Swept over all r, these lines fill a triangle
// with its apex at the sensor; rasterising that triangle row by row visits every covered cell
// exactly once, and the range of a cell is that of the line through its centre,
// r = x' h / sin(h) (x' its distance along the boresight). The exact arc instead uses the true
// distance inside the circular sector |angle| <= h.

#include "mapgrid.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace radar::mapping {

struct BeamShape {
    double sx = 0, sy = 0;       // sensor position
    double headingRad = 0;       // boresight azimuth
    double halfWidthRad = 0;     // h
    double rEnd = 0;             // farthest range to visit
    bool exactArc = false;

    double lineFactor() const { return std::sin(halfWidthRad) / halfWidthRad; } // sin(h)/h
    // Extent of the covering triangle along the boresight and the tangent of its half angle.
    double reach() const { return exactArc ? rEnd : rEnd * lineFactor(); }
    double edgeTan() const { return exactArc ? std::tan(halfWidthRad) : halfWidthRad; }
    std::array<std::array<double, 2>, 3> corners() const
    {
        const double ux = std::cos(headingRad), uy = std::sin(headingRad);
        const double L = reach(), t = edgeTan();
        return {{{sx, sy},
                 {sx + L * ux - L * t * uy, sy + L * uy + L * t * ux},
                 {sx + L * ux + L * t * uy, sy + L * uy - L * t * ux}}};
    }
};

// World cells whose centres may lie in the beam (for growing the grid first).
inline CellBox beamBox(const BeamShape &b, double res)
{
    const auto c = b.corners();
    double x0 = c[0][0], x1 = x0, y0 = c[0][1], y1 = y0;
    for (const auto &p : c) {
        x0 = std::min(x0, p[0]);
        x1 = std::max(x1, p[0]);
        y0 = std::min(y0, p[1]);
        y1 = std::max(y1, p[1]);
    }
    return {int(std::floor(x0 / res)), int(std::floor(y0 / res)), int(std::floor(x1 / res)), int(std::floor(y1 / res))};
}

// Calls row(first, count, dx, dy) for every grid row the beam's covering triangle crosses:
// cells first .. first + count - 1 (consecutive indices) are the row's cells whose centres lie
// in the triangle, dx and dy the offset of the first one's centre from the sensor. Cells of the
// apex row behind the sensor and, for the exact arc, beyond rEnd are included: callers test
// along > 0 and the distance themselves, as forEachBeamCell does.
template <typename Row>
void forEachBeamRow(const MapGrid &grid, const BeamShape &b, Row &&row)
{
    const double res = grid.resolution();
    const auto c = b.corners();
    const CellBox box = beamBox(b, res);
    for (int cy = box.y0; cy <= box.y1; ++cy) {
        const double yc = (cy + 0.5) * res;
        double xmin = 1e300, xmax = -1e300;
        for (int e = 0; e < 3; ++e) {
            const auto &p = c[e], &q = c[(e + 1) % 3];
            if ((p[1] - yc) * (q[1] - yc) > 0)
                continue;
            if (p[1] == q[1]) {
                xmin = std::min({xmin, p[0], q[0]});
                xmax = std::max({xmax, p[0], q[0]});
                continue;
            }
            const double x = p[0] + (yc - p[1]) * (q[0] - p[0]) / (q[1] - p[1]);
            xmin = std::min(xmin, x);
            xmax = std::max(xmax, x);
        }
        if (xmin > xmax)
            continue;
        const int i0 = std::max(box.x0, int(std::ceil(xmin / res - 0.5)));
        const int i1 = std::min(box.x1, int(std::floor(xmax / res - 0.5)));
        row(grid.index(i0, cy), i1 - i0 + 1, static_cast<float>((i0 + 0.5) * res - b.sx), static_cast<float>(yc - b.sy));
    }
}

// Calls op(index, range, dirX, dirY) (floats) once for every cell whose centre lies in the beam, with
// the cell's range and the unit vector from the sensor to its centre. The grid must contain
// beamBox(b, grid.resolution()).
// rowEnd() is called after each grid row (for callers that batch per row).
template <typename Op, typename RowEnd>
void forEachBeamCell(const MapGrid &grid, const BeamShape &b, Op &&op, RowEnd &&rowEnd)
{
    const float invK = static_cast<float>(1.0 / b.lineFactor());
    const float rEnd2 = static_cast<float>(b.rEnd * b.rEnd);
    // Single precision inside a row: offsets from the sensor are small, and float sqrt and
    // division cost half of double's on the hot path.
    const float fux = static_cast<float>(std::cos(b.headingRad)), uy = static_cast<float>(std::sin(b.headingRad));
    const float fres = static_cast<float>(grid.resolution());
    forEachBeamRow(grid, b, [&](std::size_t index, int count, float dx, float dy) {
        const float dy2 = dy * dy, dyAlong = dy * uy;
        for (int k = 0; k < count; ++k, ++index, dx += fres) {
            const float along = dx * fux + dyAlong;
            if (along <= 0.0f)
                continue;
            const float d2 = dx * dx + dy2;
            const float dist = std::sqrt(d2);
            float r;
            if (b.exactArc) {
                if (d2 > rEnd2)
                    continue;
                r = dist;
            } else {
                r = along * invK;
            }
            const float inv = 1.0f / dist;
            op(index, r, dx * inv, dy * inv);
        }
        rowEnd();
    });
}

template <typename Op>
void forEachBeamCell(const MapGrid &grid, const BeamShape &b, Op &&op)
{
    forEachBeamCell(grid, b, op, [] {});
}

} // namespace radar::mapping
