// The focused algorithm's footprint clip (shadowrays.h) against hand-built grids: a point
// behind a confident wall is behind it, one in front of it or within the margin is not, a ray
// past the wall's end is open, and a ray that runs along a wall within a cell of it and ends
// in front of it (at a corner) is not blocked when the wall has a normal, a point farther
// behind the wall than the clip's depth is not behind it; the clip's parameters are validated.

#include "mapgrid.h"
#include "mappingparams.h"
#include "shadowrays.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <numbers>

using namespace radar::mapping;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const float kLimit = static_cast<float>(std::log(0.65 / 0.35)); // p > 0.65 is confident

MapGrid rayGrid()
{
    MapGrid g(0.05, 64, MapGrid::Occupancy | MapGrid::Normals | MapGrid::Scanned, 0.0f);
    g.ensure({-128, -128, 255, 127});
    return g;
}

// Cells (cx0..cx1, cy0..cy1) confident (L = 2, p 0.88) with normal (nx, ny).
void wallCells(MapGrid &g, int cx0, int cx1, int cy0, int cy1, float nx, float ny)
{
    for (int cy = cy0; cy <= cy1; ++cy)
        for (int cx = cx0; cx <= cx1; ++cx) {
            const std::size_t c = g.index(cx, cy);
            g.occupancy()[c] = 2.0f;
            g.normalX()[c] = nx;
            g.normalY()[c] = ny;
        }
}

bool behindAt(ShadowRays &rays, const MapGrid &g, double headingRad, double psi, double d)
{
    const double a = headingRad + psi;
    return rays.behind(g, psi, d * std::cos(a), d * std::sin(a), d, 0.3);
}

} // namespace

TEST(ShadowRays, APointBehindAConfidentWallIsBehindItOneInFrontOrPastItsEndIsNot)
{
    // A wall at y = 2.0-2.05 m from x = -1 to 1 m facing the sensor at the origin, which looks
    // along +y. Rays 1 deg apart from 0.8 m on, the cell on the ray and one beside it.
    MapGrid g = rayGrid();
    wallCells(g, -20, 19, 40, 40, 0.0f, -1.0f);
    ShadowRays rays;
    const double heading = 90 * kDeg;
    rays.reset(0, 0, heading, 0.6, 1 * kDeg, 0.8, kLimit, 1);
    EXPECT_FALSE(behindAt(rays, g, heading, 0, 1.5)); // in front (the ray walked to 1.2 m only)
    EXPECT_FALSE(behindAt(rays, g, heading, 0, 2.2)); // on the wall, within the 0.3 m margin
    EXPECT_TRUE(behindAt(rays, g, heading, 0, 3.0));  // the same ray walked on: 1 m behind
    // 20 deg left: the ray crosses y = 2 at x = -2 tan 20 deg = -0.73 m, on the wall.
    EXPECT_TRUE(behindAt(rays, g, heading, 20 * kDeg, 3.0));
    // 40 deg right: it crosses y = 2 at x = 2 tan 40 deg = 1.68 m, past the wall's end at 1 m.
    EXPECT_FALSE(behindAt(rays, g, heading, -40 * kDeg, 3.0));
}

TEST(ShadowRays, ARayAlongAWallThatEndsInFrontOfItIsNotBlocked)
{
    // The sensor at the origin looks along +x; a side wall at y = 0.5-0.55 m from x = 1 to 5 m
    // faces it (normal -y). The ray 6 deg left rises 0.105 m per metre: the cell beside it
    // touches the wall's row from about 4.3 m on, so the wall is found there. A corner point
    // at (5.025, 0.49) m, on that ray and 0.035 m in front of the wall's line, is not behind it;
    // a point on the ray at 9 m, 0.42 m behind the line, is. Without the wall's normal the
    // distance alone decides, and the corner point is taken as behind.
    for (const bool normals : {true, false}) {
        MapGrid g = rayGrid();
        wallCells(g, 20, 99, 10, 10, 0.0f, normals ? -1.0f : 0.0f);
        ShadowRays rays;
        rays.reset(0, 0, 0, 0.6, 1 * kDeg, 0.8, kLimit, 1);
        const double corner = std::hypot(5.025, 0.49), psi = std::atan2(0.49, 5.025);
        ASSERT_NEAR(psi / kDeg, 5.57, 0.01); // the 6 deg ray is the nearest
        EXPECT_EQ(rays.behind(g, psi, 5.025, 0.49, corner, 0.3), !normals) << normals;
        EXPECT_TRUE(behindAt(rays, g, 0, 6 * kDeg, 9.0)) << normals;
    }
}

TEST(ShadowRays, OnlyPointsWithinTheDepthBehindTheWallAreBehindIt)
{
    // The wall of the first test (row y = 2.0-2.05 m, centre 2.025 m, normal -y). On the
    // boresight a point at 3 m lies 0.975 m behind the wall's line, one at 5 m 2.975 m: with a
    // depth of 2.5 m only the first is behind (a surface that far behind a brick wall answers
    // through it); with depth 0 both are. Without a normal the distance along the ray from
    // where the wall was met (2.0 or 2.05 m) decides: 4.4 m is within 2.5 m of it, 4.6 m not.
    for (const bool normals : {true, false}) {
        MapGrid g = rayGrid();
        wallCells(g, -20, 19, 40, 40, 0.0f, normals ? -1.0f : 0.0f);
        ShadowRays rays;
        rays.reset(0, 0, 90 * kDeg, 0.6, 1 * kDeg, 0.8, kLimit, 1);
        const auto at = [&](double d, double depth) { return rays.behind(g, 0.0, 0.0, d, d, 0.3, depth); };
        if (normals) {
            EXPECT_TRUE(at(3.0, 2.5));
            EXPECT_FALSE(at(5.0, 2.5));
            EXPECT_TRUE(at(5.0, 0.0));
        } else {
            EXPECT_TRUE(at(4.4, 2.5));
            EXPECT_FALSE(at(4.6, 2.5));
            EXPECT_TRUE(at(4.6, 0.0));
        }
    }
}

TEST(ShadowRays, TheClipKeysAreReadAndValidated)
{
    MappingParams p;
    std::string error;
    EXPECT_EQ(p.focusShadowClipDeg, 1.0); // on by default, to 2.5 m behind the wall (docs/mapping.md)
    EXPECT_EQ(p.focusShadowClipDepthM, 2.5);
    EXPECT_TRUE(paramsFromJson(nlohmann::json{{"focusShadowClipDeg", 0.0}, {"focusShadowClipDepthM", 4.0}}, p, error)) << error;
    EXPECT_EQ(p.focusShadowClipDeg, 0.0);
    EXPECT_EQ(p.focusShadowClipDepthM, 4.0);
    for (const char *key : {"focusShadowClipDeg", "focusShadowClipDepthM"})
        for (double bad : {-1.0, 26.0}) {
            MappingParams q;
            EXPECT_FALSE(paramsFromJson(nlohmann::json{{key, bad}}, q, error)) << key << bad;
            EXPECT_NE(error.find(key), std::string::npos) << error;
            EXPECT_EQ(q.focusShadowClipDeg, 1.0); // nothing changed
            EXPECT_EQ(q.focusShadowClipDepthM, 2.5);
        }
}
