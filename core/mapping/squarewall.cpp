#include "squarewall.h"

#include <algorithm>
#include <cmath>

namespace radar::mapping {

double squareWallHalfSpan(double rangeM, double binM, double halfWidthRad)
{
    if (!(rangeM > 0) || !(binM > 0))
        return 0;
    return std::min(halfWidthRad, std::acos(rangeM / (rangeM + binM)));
}

int placeSquareWall(MapGrid &g, const BeamShape &beam, const SquareWall &w)
{
    if (!(w.rangeM > 0) || !(w.logOdds > 0))
        return 0;
    const double ux = std::cos(beam.headingRad), uy = std::sin(beam.headingRad);
    const double res = g.resolution(), sr = w.sigmaRangeM, sa = w.sigmaAngleRad;
    // The line's extent: along the boresight r +- 2.5 sigma, across it out to the span's end
    // plus 2.5 sigma of angle.
    const double across = w.rangeM * std::tan(w.halfSpanRad + 2.5 * sa) + res;
    const double a0 = w.rangeM - 2.5 * sr, a1 = w.rangeM + 2.5 * sr;
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (double a : {a0, a1})
        for (double c : {-across, across}) {
            const double x = beam.sx + a * ux - c * uy, y = beam.sy + a * uy + c * ux;
            x0 = std::min(x0, x);
            x1 = std::max(x1, x);
            y0 = std::min(y0, y);
            y1 = std::max(y1, y);
        }
    const CellBox box = g.cellsWithin(x0, y0, x1, y1);
    float *L = g.occupancy().data(), *nx = g.normalX().data(), *ny = g.normalY().data();
    std::uint16_t *seen = g.scanned().data();
    const double tanSpan = std::tan(w.halfSpanRad);
    int changed = 0;
    for (int cy = box.y0; cy <= box.y1; ++cy)
        for (int cx = box.x0; cx <= box.x1; ++cx) {
            const double dx = (cx + 0.5) * res - beam.sx, dy = (cy + 0.5) * res - beam.sy;
            const double along = dx * ux + dy * uy, cross = ux * dy - uy * dx;
            const double zr = (along - w.rangeM) / sr;
            if (along <= 0 || std::abs(zr) > 2.51)
                continue;
            // Beyond the span's end, the angular distance from it (atan only there).
            const double t = std::abs(cross) / along;
            const double za = t <= tanSpan ? 0.0 : (std::atan(t) - w.halfSpanRad) / sa;
            const double e = std::exp(-0.5 * (zr * zr + za * za));
            if (e < 0.05)
                continue;
            const std::size_t c = g.index(cx, cy);
            L[c] = static_cast<float>(std::min<double>(L[c] + w.logOdds * e, w.maxLogOdds));
            nx[c] -= static_cast<float>(e * ux);
            ny[c] -= static_cast<float>(e * uy);
            seen[c] |= 1;
            ++changed;
        }
    return changed;
}

} // namespace radar::mapping
