#include "geometry.h"

namespace radar::sim {

double wrapPi(double a)
{
    a = std::remainder(a, 2.0 * kPi);
    return a <= -kPi ? a + 2.0 * kPi : a;
}

Vec2 mirror(Vec2 p, Vec2 a, Vec2 b)
{
    const Vec2 d = b - a;
    const double k = (p - a).dot(d) / d.dot(d);
    const Vec2 foot = a + d * k;
    return foot * 2.0 - p;
}

double side(Vec2 p, Vec2 a, Vec2 b)
{
    return (b - a).cross(p - a);
}

} // namespace radar::sim
