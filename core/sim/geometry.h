#pragma once
// Small 2-D geometry for the echo model: vectors, segment crossings, mirror images.

#include <array>
#include <cmath>
#include <optional>

namespace radar::sim {

struct Vec2 {
    double x = 0, y = 0;
    Vec2() = default;
    Vec2(double x_, double y_) : x(x_), y(y_) {}
    explicit Vec2(const std::array<double, 2> &a) : x(a[0]), y(a[1]) {}
    Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
    Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
    Vec2 operator*(double k) const { return {x * k, y * k}; }
    double dot(Vec2 o) const { return x * o.x + y * o.y; }
    double cross(Vec2 o) const { return x * o.y - y * o.x; }
    double norm() const { return std::hypot(x, y); }
};

inline constexpr double kPi = 3.14159265358979323846;
inline double degToRad(double d) { return d * kPi / 180.0; }
inline double radToDeg(double r) { return r * 180.0 / kPi; }
double wrapPi(double a);   // to (-pi, pi]

// Where the segment p->q crosses the segment a->b: the fraction along p->q (0..1), if it does.
// Touching at p itself (fraction below `minFraction`) does not count, so a path does not cross
// the surface it starts or ends on. Inline and division-free until a crossing is certain: the
// echo model runs it for every path and surface of every acquisition.
inline std::optional<double> crossing(Vec2 p, Vec2 q, Vec2 a, Vec2 b, double minFraction = 1e-9,
                                      double maxFraction = 1.0 - 1e-9)
{
    const Vec2 r = q - p, s = b - a;
    double denom = r.cross(s);
    const Vec2 ap = a - p;
    double tNum = ap.cross(s), uNum = ap.cross(r);
    if (denom < 0)
        denom = -denom, tNum = -tNum, uNum = -uNum;
    // Parallel (grazing) paths do not cross; otherwise 0 <= u <= 1 and t in range, scaled.
    if (denom < 1e-15 || uNum < 0.0 || uNum > denom || tNum < minFraction * denom || tNum > maxFraction * denom)
        return std::nullopt;
    return tNum / denom;
}

// Mirror image of point p across the infinite line through a and b.
Vec2 mirror(Vec2 p, Vec2 a, Vec2 b);

// Signed side of p relative to the directed line a->b (positive on the left).
double side(Vec2 p, Vec2 a, Vec2 b);

} // namespace radar::sim
