#include "wallbridge.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace radar::mapping {

namespace {

struct Unit {
    double x = 0, y = 0;
    bool valid = false;
};

constexpr double kDashMaxM = 3.0; // longest run of confident cells crossed to find a gap

Unit normalAt(const MapGrid &g, std::size_t c)
{
    const double nx = g.normalX()[c], ny = g.normalY()[c], n = std::hypot(nx, ny);
    if (!(n > 0))
        return {};
    return {nx / n, ny / n, true};
}

// The last cell of the run of confident cells that (cx, cy) belongs to, along (tx, ty): a dash
// is crossed to its end before a gap is looked for (one cell beside the line still counts as
// on it: a dash is a cell or two thick).
void dashEnd(const MapGrid &g, int cx, int cy, const Unit &n, double tx, double ty, const BridgeOptions &o, int &ex,
             int &ey)
{
    const float *L = g.occupancy().data();
    ex = cx;
    ey = cy;
    double px = cx, py = cy; // fractional position on the wall's line, in cells
    const int limit = static_cast<int>(std::ceil(kDashMaxM / g.resolution()));
    for (int k = 1; k <= limit; ++k) {
        bool found = false;
        for (int j : {0, 1, -1}) {
            const double qx = px + tx + j * n.x, qy = py + ty + j * n.y;
            const int x = static_cast<int>(std::lround(qx)), y = static_cast<int>(std::lround(qy));
            if (!g.contains(x, y) || !(L[g.index(x, y)] > o.confidentLogOdds))
                continue;
            px = qx;
            py = qy;
            ex = x;
            ey = y;
            found = true;
            break;
        }
        if (!found)
            return;
    }
}

// The nearest confident cell beyond a gap along direction (tx, ty) from the dash end (cx, cy),
// within a cone of the tolerance around it. A confident cell whose normal does not agree, or
// that lies off the wall's line, ends the search with nothing.
bool findEnd(const MapGrid &g, int cx, int cy, const Unit &n, double tx, double ty, const BridgeOptions &o,
             int &ex, int &ey)
{
    const float *L = g.occupancy().data();
    const double tol = o.normalTolDeg * std::numbers::pi / 180.0;
    const double cosTol = std::cos(tol), sinTol = std::sin(tol), tanTol = std::tan(tol);
    const int steps = static_cast<int>(std::floor(o.maxGapM / g.resolution())) + 1;
    for (int k = 2; k <= steps; ++k) {
        const int lateral = static_cast<int>(std::floor(k * tanTol + 0.5));
        for (int j = 0; j <= lateral; ++j)
            for (int side : {1, -1}) {
                if (j == 0 && side < 0)
                    continue;
                const int x = cx + static_cast<int>(std::lround(k * tx + side * j * n.x));
                const int y = cy + static_cast<int>(std::lround(k * ty + side * j * n.y));
                if (!g.contains(x, y))
                    continue;
                const std::size_t c = g.index(x, y);
                if (!(L[c] > o.confidentLogOdds))
                    continue;
                const Unit m = normalAt(g, c);
                if (!m.valid || m.x * n.x + m.y * n.y < cosTol)
                    return false; // another surface (a corner, an arc): not the same wall
                // The joining line must run along the wall (perpendicular to the normals).
                const double dx = x - cx, dy = y - cy, len = std::hypot(dx, dy);
                const double mx = n.x + m.x, my = n.y + m.y, ml = std::hypot(mx, my);
                if (std::abs(dx * mx + dy * my) / (len * ml) > sinTol)
                    return false;
                ex = x;
                ey = y;
                return true;
            }
    }
    return false;
}

} // namespace

int bridgeWall(MapGrid &g, int cx, int cy, const BridgeOptions &o)
{
    if (!g.contains(cx, cy))
        return 0;
    float *L = g.occupancy().data(), *nx = g.normalX().data(), *ny = g.normalY().data();
    const std::uint16_t *seen = g.scanned().data();
    const std::size_t a = g.index(cx, cy);
    const Unit n = normalAt(g, a);
    if (!(L[a] > o.confidentLogOdds) || !n.valid)
        return 0;
    int filled = 0;
    for (int dir : {1, -1}) {
        const double tx = -n.y * dir, ty = n.x * dir; // along the wall
        int sx = cx, sy = cy, ex = 0, ey = 0;
        dashEnd(g, cx, cy, n, tx, ty, o, sx, sy);
        if (!findEnd(g, sx, sy, n, tx, ty, o, ex, ey))
            continue;
        const std::size_t b = g.index(ex, ey);
        const Unit m = normalAt(g, b);
        const double mx = n.x + m.x, my = n.y + m.y, ml = std::hypot(mx, my);
        const float level = std::min(L[g.index(sx, sy)], L[b]);
        // Every gap cell must have been in a beam and not have been seen free; else the gap is
        // real (or unknown) and stays open.
        const int steps = 2 * std::max(std::abs(ex - sx), std::abs(ey - sy));
        bool open = false;
        for (int s = 1; s < steps && !open; ++s) {
            const int x = sx + static_cast<int>(std::lround(double(ex - sx) * s / steps));
            const int y = sy + static_cast<int>(std::lround(double(ey - sy) * s / steps));
            const std::size_t c = g.index(x, y);
            open = !seen[c] || L[c] < o.freeLogOdds;
        }
        if (open)
            continue;
        for (int s = 1; s < steps; ++s) {
            const int x = sx + static_cast<int>(std::lround(double(ex - sx) * s / steps));
            const int y = sy + static_cast<int>(std::lround(double(ey - sy) * s / steps));
            const std::size_t c = g.index(x, y);
            if (L[c] >= level)
                continue;
            L[c] = level;
            nx[c] = static_cast<float>(mx / ml);
            ny[c] = static_cast<float>(my / ml);
            ++filled;
        }
    }
    return filled;
}

} // namespace radar::mapping
