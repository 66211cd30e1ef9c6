#include "geometry.h"

namespace radar::sim {

double wrapPi(double a)
{
    a = std::remainder(a, 2.0 * kPi);
    return a <= -kPi ? a + 2.0 * kPi : a;
}

std::optional<double> crossing(Vec2 p, Vec2 q, Vec2 a, Vec2 b, double minFraction, double maxFraction)
{
    const Vec2 r = q - p, s = b - a;
    const double denom = r.cross(s);
    if (std::abs(denom) < 1e-15)
        return std::nullopt; // parallel: a grazing path does not cross a surface
    const Vec2 ap = a - p;
    const double t = ap.cross(s) / denom;  // along p->q
    const double u = ap.cross(r) / denom;  // along a->b
    if (t < minFraction || t > maxFraction || u < 0.0 || u > 1.0)
        return std::nullopt;
    return t;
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
