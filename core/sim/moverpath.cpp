#include "moverpath.h"

#include <cmath>
#include <vector>

namespace radar::sim {

MoverState moverState(const Mover &mover, double tS)
{
    std::vector<Vec2> points;
    for (const auto &p : mover.path)
        points.emplace_back(p);
    if (mover.loop)
        points.push_back(points.front());
    double length = 0;
    for (std::size_t i = 1; i < points.size(); ++i)
        length += (points[i] - points[i - 1]).norm();
    if (points.size() < 2 || length <= 0 || mover.speedMps <= 0)
        return {points.front(), {}};
    double s = mover.speedMps * std::max(0.0, tS);
    if (mover.loop)
        s = std::fmod(s, length);
    else if (s >= length)
        return {points.back(), {}};
    for (std::size_t i = 1; i < points.size(); ++i) {
        const Vec2 d = points[i] - points[i - 1];
        const double len = d.norm();
        if (s <= len && len > 0) {
            const Vec2 dir = d * (1.0 / len);
            return {points[i - 1] + dir * s, dir * mover.speedMps};
        }
        s -= len;
    }
    return {points.back(), {}};
}

} // namespace radar::sim
