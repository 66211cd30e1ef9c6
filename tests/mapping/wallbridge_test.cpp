// The focused algorithm's wall bridge against hand-built grids: the gap between two dashes of
// one wall is filled, doorways, corners, free and unseen gaps stay open, and the mapper's
// defaults leave l-hall's doorway open.

#include "mapgrid.h"
#include "wallbridge.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace radar::mapping;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
} // namespace

namespace {

// A log-odds grid with the Occupancy, Normals and Scanned layers, every cell seen at L = 0.
MapGrid bridgeGrid()
{
    MapGrid g(0.05, 64, MapGrid::Occupancy | MapGrid::Normals | MapGrid::Scanned, 0.0f);
    g.ensure({0, 0, 127, 63});
    std::fill(g.scanned().begin(), g.scanned().end(), std::uint16_t(1));
    return g;
}

// Cells [x0, x1] of row y set confident (L = level) with normal (nx, ny).
void dash(MapGrid &g, int x0, int x1, int y, float level, double nx = 0, double ny = -1)
{
    for (int x = x0; x <= x1; ++x) {
        const std::size_t c = g.index(x, y);
        g.occupancy()[c] = level;
        g.normalX()[c] = static_cast<float>(nx);
        g.normalY()[c] = static_cast<float>(ny);
    }
}

// The options the cases below are computed for: gaps up to 0.8 m, 20 deg, p 0.27 free.
BridgeOptions caseOptions()
{
    BridgeOptions o;
    o.maxGapM = 0.8;
    o.normalTolDeg = 20.0;
    o.freeLogOdds = -1.0f;
    return o;
}

} // namespace

TEST(WallBridge, FillsTheGapBetweenTwoDashesOfOneWall)
{
    // Dashes x 10..19 and 30..39 of row 20 (normals south), gap 20..29 = 0.5 m: from a cell
    // in the first dash the bridge crosses the dash to x 19 and fills x 20..29 with the weaker
    // end's log-odds (2.0) and the wall's normal; nothing else changes.
    MapGrid g = bridgeGrid();
    dash(g, 10, 19, 20, 3.0f);
    dash(g, 30, 39, 20, 2.0f);
    const std::vector<float> before = g.occupancy();
    EXPECT_EQ(bridgeWall(g, 12, 20, caseOptions()), 10);
    for (int x = 20; x <= 29; ++x) {
        EXPECT_FLOAT_EQ(g.occupancy()[g.index(x, 20)], 2.0f) << x;
        EXPECT_FLOAT_EQ(g.normalY()[g.index(x, 20)], -1.0f) << x;
    }
    int changed = 0;
    for (std::size_t i = 0; i < before.size(); ++i)
        changed += before[i] != g.occupancy()[i];
    EXPECT_EQ(changed, 10);
    EXPECT_EQ(bridgeWall(g, 12, 20, caseOptions()), 0); // bridged: nothing left to fill
}

TEST(WallBridge, LeavesDoorwaysCornersFreeGapsAndUnseenGapsOpen)
{
    BridgeOptions o = caseOptions(); // 0.8 m, 20 deg, p 0.27
    {
        MapGrid g = bridgeGrid(); // a gap of 18 cells = 0.9 m > 0.8 m: a doorway
        dash(g, 10, 19, 20, 3.0f);
        dash(g, 38, 45, 20, 3.0f);
        EXPECT_EQ(bridgeWall(g, 12, 20, o), 0);
    }
    {
        MapGrid g = bridgeGrid(); // the far dash's normal 30 deg off: another surface
        dash(g, 10, 19, 20, 3.0f);
        dash(g, 30, 39, 20, 3.0f, std::sin(30 * kDeg), -std::cos(30 * kDeg));
        EXPECT_EQ(bridgeWall(g, 12, 20, o), 0);
        o.normalTolDeg = 35;
        EXPECT_EQ(bridgeWall(g, 12, 20, o), 10);
        o.normalTolDeg = 20;
    }
    {
        MapGrid g = bridgeGrid(); // a gap cell seen free (p 0.2 < 0.27)
        dash(g, 10, 19, 20, 3.0f);
        dash(g, 30, 39, 20, 3.0f);
        g.occupancy()[g.index(25, 20)] = std::log(0.2f / 0.8f);
        EXPECT_EQ(bridgeWall(g, 12, 20, o), 0);
    }
    {
        MapGrid g = bridgeGrid(); // a gap cell no beam covered
        dash(g, 10, 19, 20, 3.0f);
        dash(g, 30, 39, 20, 3.0f);
        g.scanned()[g.index(25, 20)] = 0;
        EXPECT_EQ(bridgeWall(g, 12, 20, o), 0);
    }
    {
        MapGrid g = bridgeGrid(); // the second dash 6 cells off the wall's line: its first cell in
        dash(g, 10, 19, 20, 3.0f); // the 20 deg cone, 16 cells on and 6 off, is 20.6 deg off
        dash(g, 30, 39, 26, 3.0f);
        EXPECT_EQ(bridgeWall(g, 12, 20, o), 0);
    }
    {
        MapGrid g = bridgeGrid(); // not a confident cell: nothing to bridge from
        dash(g, 10, 19, 20, 0.5f);
        dash(g, 30, 39, 20, 3.0f);
        EXPECT_EQ(bridgeWall(g, 12, 20, o), 0);
    }
}

TEST(WallBridge, TheMappersDefaultsLeaveADoorwayAndAFreeGapOpen)
{
    // BridgeOptions{} = the mapper's defaults (1.1 m, 12 deg, p 0.125). l-hall's doorway is
    // 1.2 m wide: dashes ending at x 19 and starting at x 44 (24 cells between them) stay
    // apart; a 1.0 m gap (x 20..39) is bridged unless one of its cells is at the free bound.
    const BridgeOptions o;
    {
        MapGrid g = bridgeGrid();
        dash(g, 10, 19, 20, 3.0f);
        dash(g, 44, 50, 20, 3.0f);
        EXPECT_EQ(bridgeWall(g, 12, 20, o), 0);
    }
    {
        MapGrid g = bridgeGrid();
        dash(g, 10, 19, 20, 3.0f);
        dash(g, 40, 50, 20, 3.0f);
        g.occupancy()[g.index(30, 20)] = std::log(0.2f / 0.8f); // seen free, but not at the bound
        EXPECT_EQ(bridgeWall(g, 12, 20, o), 20);
    }
    {
        MapGrid g = bridgeGrid();
        dash(g, 10, 19, 20, 3.0f);
        dash(g, 40, 50, 20, 3.0f);
        g.occupancy()[g.index(30, 20)] = std::log(0.12f / 0.88f); // at the free bound
        EXPECT_EQ(bridgeWall(g, 12, 20, o), 0);
    }
}
