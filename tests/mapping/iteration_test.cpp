// Cell iteration (5.5.1): the straight-line approximation of the arc and the exact arc.

#include "beamiterator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

using namespace radar::mapping;

namespace {

struct Visit {
    std::size_t index;
    double r, dx, dy;
};

std::vector<Visit> visits(const BeamShape &b, double res, MapGrid &g)
{
    g.ensure(beamBox(b, res));
    std::vector<Visit> out;
    forEachBeamCell(g, b, [&](std::size_t i, float r, float dx, float dy) { out.push_back({i, r, dx, dy}); });
    return out;
}

BeamShape beam(bool exact, double headingDeg)
{
    BeamShape b;
    b.sx = 0.02;
    b.sy = -0.03;
    b.headingRad = headingDeg * std::numbers::pi / 180.0;
    b.halfWidthRad = 13.0 * std::numbers::pi / 180.0;
    b.rEnd = 10.0;
    b.exactArc = exact;
    return b;
}

} // namespace

TEST(BeamIteration, LineApproximationErrorIs21CmAtMaximumRange)
{
    // Thesis 5.5.1: at r_max = 25 m the least-squares line lies r (1 - sin h / h) inside the arc.
    BeamShape b = beam(false, 0);
    EXPECT_NEAR(25.0 * (1.0 - b.lineFactor()), 0.213, 0.001);
}

TEST(BeamIteration, EachCellOnceWithTheRangeOfItsLine)
{
    for (double heading : {0.0, 37.0, 90.0, 181.0, -123.0}) {
        MapGrid g(0.05, 64, MapGrid::Occupancy, 0.5f);
        const BeamShape b = beam(false, heading);
        const auto v = visits(b, 0.05, g);
        std::set<std::size_t> unique;
        const double ux = std::cos(b.headingRad), uy = std::sin(b.headingRad);
        for (const Visit &x : v) {
            unique.insert(x.index);
            const int col = int(x.index % g.width()) + g.originX(), row = int(x.index / g.width()) + g.originY();
            const double cx = (col + 0.5) * 0.05 - b.sx, cy = (row + 0.5) * 0.05 - b.sy;
            const double along = cx * ux + cy * uy, across = -cx * uy + cy * ux;
            EXPECT_NEAR(x.r, along / b.lineFactor(), 1e-4); // single precision
            EXPECT_LE(std::abs(across), along * b.halfWidthRad + 1e-5); // inside the swept triangle
            EXPECT_NEAR(std::hypot(x.dx, x.dy), 1.0, 1e-6);
            EXPECT_LE(x.r, b.rEnd + 1e-4);
        }
        EXPECT_EQ(unique.size(), v.size()) << heading;
        // The covered area is the triangle's: L^2 tan(alpha) with L = rEnd sin h / h, tan alpha = h.
        const double L = b.rEnd * b.lineFactor();
        EXPECT_NEAR(v.size() * 0.05 * 0.05, L * L * b.halfWidthRad, 0.02 * L * L * b.halfWidthRad) << heading;
    }
}

TEST(BeamIteration, ExactArcCoversTheCircularSector)
{
    MapGrid g(0.05, 64, MapGrid::Occupancy, 0.5f);
    const BeamShape b = beam(true, 60.0);
    const auto v = visits(b, 0.05, g);
    std::set<std::size_t> unique;
    for (const Visit &x : v) {
        unique.insert(x.index);
        EXPECT_LE(x.r, b.rEnd + 1e-4);
        const double off = std::remainder(std::atan2(x.dy, x.dx) - b.headingRad, 2 * std::numbers::pi);
        EXPECT_LE(std::abs(off), b.halfWidthRad + 1e-5);
    }
    EXPECT_EQ(unique.size(), v.size());
    const double sector = b.halfWidthRad * b.rEnd * b.rEnd; // (2h / 2) r^2
    EXPECT_NEAR(v.size() * 0.05 * 0.05, sector, 0.02 * sector);
}
