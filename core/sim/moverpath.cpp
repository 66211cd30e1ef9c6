#include "moverpath.h"

#include <cmath>
#include <algorithm>

namespace radar::sim {

MoverState moverState(const Mover &mover, double tS)
{
    // A looping path is closed: one more edge from the last point back to the first.
    const std::size_t points = mover.path.size();
    const std::size_t edges = mover.loop ? points : points - 1;
    auto point = [&](std::size_t i) { return Vec2(mover.path[i % points]); };
    double length = 0;
    for (std::size_t i = 0; i < edges; ++i)
        length += (point(i + 1) - point(i)).norm();
    if (points < 2 || length <= 0 || mover.speedMps <= 0)
        return {point(0), {}};
    double s = mover.speedMps * std::max(0.0, tS);
    if (mover.loop)
        s = std::fmod(s, length);
    else if (s >= length)
        return {point(points - 1), {}};
    for (std::size_t i = 0; i < edges; ++i) {
        const Vec2 d = point(i + 1) - point(i);
        const double len = d.norm();
        if (s <= len && len > 0) {
            const Vec2 dir = d * (1.0 / len);
            return {point(i) + dir * s, dir * mover.speedMps};
        }
        s -= len;
    }
    return {point(edges), {}};
}

} // namespace radar::sim
