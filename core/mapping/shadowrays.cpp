#include "shadowrays.h"

#include <algorithm>
#include <cmath>

namespace radar::mapping {

namespace {
constexpr float kOpen = 1e30f;
}

void ShadowRays::reset(double sx, double sy, double headingRad, double spanRad, double stepRad, double startM,
                       float limit, int widthCells)
{
    m_sx = sx;
    m_sy = sy;
    m_heading = headingRad;
    m_step = stepRad;
    m_start = startM;
    m_limit = limit;
    m_width = widthCells;
    m_half = std::max(0, static_cast<int>(std::ceil(spanRad / stepRad)));
    // Reused: no allocation per measurement once the vector has grown.
    Ray open;
    open.walked = static_cast<float>(startM);
    open.block = kOpen;
    m_rays.assign(static_cast<std::size_t>(2 * m_half + 1), open);
}

const ShadowRays::Ray &ShadowRays::walk(const MapGrid &grid, int k, double upToM)
{
    Ray &ray = m_rays[static_cast<std::size_t>(k)];
    if (ray.block < kOpen || ray.walked >= upToM)
        return ray;
    // A cell at a time along the ray, looking at the cell on it and `m_width` beside it (a
    // wall passed at a grazing angle is mapped in dashes, and a single line slips through).
    const double a = m_heading + (k - m_half) * m_step, ux = std::cos(a), uy = std::sin(a), res = grid.resolution();
    const float *L = grid.occupancy().data();
    const float *NX = grid.normalX().empty() ? nullptr : grid.normalX().data();
    const float *NY = grid.normalY().empty() ? nullptr : grid.normalY().data();
    double d = ray.walked;
    for (; d < upToM; d += res) {
        for (int w = -m_width; w <= m_width; ++w) {
            const int cx = static_cast<int>(std::floor((m_sx + d * ux - w * res * uy) / res));
            const int cy = static_cast<int>(std::floor((m_sy + d * uy + w * res * ux) / res));
            if (!grid.contains(cx, cy))
                continue;
            const std::size_t c = grid.index(cx, cy);
            if (!(L[c] > m_limit))
                continue;
            ray.block = static_cast<float>(d);
            ray.walked = ray.block;
            ray.x = static_cast<float>((cx + 0.5) * res);
            ray.y = static_cast<float>((cy + 0.5) * res);
            const float nx = NX ? NX[c] : 0.0f, ny = NY ? NY[c] : 0.0f, n = std::hypot(nx, ny);
            ray.nx = n > 0 ? nx / n : 0.0f;
            ray.ny = n > 0 ? ny / n : 0.0f;
            return ray;
        }
    }
    ray.walked = static_cast<float>(d);
    return ray;
}

bool ShadowRays::behind(const MapGrid &grid, double psi, double x, double y, double d, double marginM, double depthM)
{
    const int k = std::clamp(static_cast<int>(std::lround(psi / m_step)), -m_half, m_half) + m_half;
    const Ray &ray = walk(grid, k, d - marginM);
    if (!(d > ray.block + marginM))
        return false;
    if (ray.nx == 0.0f && ray.ny == 0.0f)
        return !(depthM > 0) || d - ray.block <= depthM;
    const double behindM = -((x - ray.x) * ray.nx + (y - ray.y) * ray.ny);
    return behindM > marginM && (!(depthM > 0) || behindM <= depthM);
}

} // namespace radar::mapping
