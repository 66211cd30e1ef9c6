#pragma once
// A heading as people read it: 0 to 360 degrees. A trajectory's heading keeps turning past 360
// (a drive of loops reads 450, turning back reads -90); the Devices and Map docks show the same
// frame's heading, so they use this one function.

#include <cmath>

namespace radar::widgets {

inline double compassHeadingDeg(double deg)
{
    if (!std::isfinite(deg))
        return deg; // an unknown heading stays unknown
    const double h = std::fmod(deg, 360.0);
    const double out = h < 0 ? h + 360.0 : h;
    // -1e-17 + 360 rounds to 360; -0.0 would print as "-0.0".
    return out >= 360.0 ? 0.0 : out + 0.0;
}

} // namespace radar::widgets
