#include "trajectory.h"

#include "geometry.h"

#include <cmath>

namespace radar::sim {

RobotPose trajectoryPose(const Trajectory &trajectory, double tS)
{
    const auto &w = trajectory.waypoints;
    if (w.empty())
        return {};
    if (tS <= w.front().t)
        return {w.front().x, w.front().y, w.front().headingDeg};
    for (std::size_t i = 1; i < w.size(); ++i) {
        if (tS > w[i].t)
            continue;
        const double u = (tS - w[i - 1].t) / (w[i].t - w[i - 1].t);
        auto lerp = [u](double a, double b) { return a + u * (b - a); };
        return {lerp(w[i - 1].x, w[i].x), lerp(w[i - 1].y, w[i].y), lerp(w[i - 1].headingDeg, w[i].headingDeg)};
    }
    return {w.back().x, w.back().y, w.back().headingDeg};
}

double sweeperAngle(const Trajectory &trajectory, double tS)
{
    if (!trajectory.sweeper)
        return 0.0;
    const auto [amplitude, period] = *trajectory.sweeper;
    return amplitude * std::sin(2.0 * kPi * tS / period);
}

} // namespace radar::sim
