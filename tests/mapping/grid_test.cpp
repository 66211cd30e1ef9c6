// The map representation (5.3): tiled growth that never moves what is mapped, memory per cell.

#include "synthetic.h"

#include <gtest/gtest.h>

using namespace radar::mapping;
using namespace radar::mapping::test;

TEST(MapGrid, GrowsInWholeAlignedTilesAndKeepsCells)
{
    MapGrid g(0.05, 64, MapGrid::All, 0.5f);
    EXPECT_EQ(g.cellCount(), 0u);
    EXPECT_TRUE(g.ensure({3, 5, 10, 70}));
    EXPECT_EQ(g.originX(), 0);
    EXPECT_EQ(g.originY(), 0);
    EXPECT_EQ(g.width(), 64);
    EXPECT_EQ(g.height(), 128);
    g.occupancy()[g.index(10, 70)] = 0.9f;
    g.normalX()[g.index(10, 70)] = 0.6f;
    g.scanned()[g.index(10, 70)] = 5;
    EXPECT_FALSE(g.ensure({0, 0, 63, 127}));
    EXPECT_TRUE(g.ensure({-1, -200, 5, 5}));
    EXPECT_EQ(g.originX(), -64);
    EXPECT_EQ(g.originY(), -256);
    EXPECT_EQ(g.width(), 128);
    EXPECT_EQ(g.height(), 384);
    EXPECT_EQ(g.occupancy()[g.index(10, 70)], 0.9f);
    EXPECT_EQ(g.normalX()[g.index(10, 70)], 0.6f);
    EXPECT_EQ(g.scanned()[g.index(10, 70)], 5);
    EXPECT_EQ(g.occupancy()[g.index(-64, -256)], 0.5f);
    EXPECT_EQ(g.aMax()[g.index(-64, -256)], MapGrid::kNoReturn);
    EXPECT_EQ(g.worldCell(-0.01), -1);
    EXPECT_EQ(g.worldCell(0.049), 0);
}

TEST(MapGrid, BytesPerCellFitAHundredMetreSquareIn128MB)
{
    EXPECT_EQ(MapGrid::bytesPerCell(MapGrid::All), 22u);
    EXPECT_EQ(MapGrid::bytesPerCell(MapGrid::Occupancy | MapGrid::Scanned), 6u);
    MapGrid g(0.05, 64, MapGrid::All, 0.5f);
    g.ensure({0, 0, 1999, 1999}); // 100 m x 100 m
    const std::size_t bytes = g.cellCount() * g.bytesPerCell();
    EXPECT_GE(g.cellCount(), 4000000u);
    EXPECT_LT(bytes, 128u * 1024 * 1024);
    EXPECT_EQ(g.occupancy().size() * 4 + g.normalX().size() * 8 + g.aMax().size() * 4 + g.scanned().size() * 2
                  + g.pMin().size() * 4,
              bytes);
}

TEST(RadarMapper, GrowthNeverMovesWhatIsMapped)
{
    GroundTruth truth = {wall(4.0, -3.0, 4.0, 3.0), wall(-40.0, 30.0, 40.0, 30.0)};
    IdealProfiler prof(truth, {});
    MappingParams p;
    p.resolutionM = 0.1;
    auto mapper = makeMapper(Algorithm::Radar, p);
    mapDrive(*mapper, prof, {{0.0, 0.0, 1.0, 0.0}});
    const MapSnapshot a = mapper->snapshot();
    // Far away, looking away from the first wall: the grid must grow towards -x and +y.
    mapDrive(*mapper, prof, {{-30.0, 20.0, 1.0, 90.0}});
    const MapSnapshot b = mapper->snapshot();
    ASSERT_LT(b.originX, a.originX);
    ASSERT_GT(b.height, a.height);
    EXPECT_EQ(b.originXm() + (a.originX - b.originX) * b.resolution, a.originXm());
    int compared = 0;
    for (int row = 0; row < a.height; ++row)
        for (int col = 0; col < a.width; ++col) {
            const std::size_t i = a.index(col, row);
            const std::size_t j = b.index(col + a.originX - b.originX, row + a.originY - b.originY);
            ASSERT_EQ(a.occupancy[i], b.occupancy[j]);
            ASSERT_EQ(a.directions[i], b.directions[j]);
            ASSERT_EQ(a.normalX[i], b.normalX[j]);
            compared += a.observed(i);
        }
    EXPECT_GT(compared, 100);
}

TEST(Mapper, RegionSnapshotIsTheSameCellsAsTheWholeMap)
{
    GroundTruth truth = {wall(4.0, -3.0, 4.0, 3.0)};
    for (Algorithm a : {Algorithm::Radar, Algorithm::LogOdds}) {
        IdealProfiler prof(truth, {});
        MappingParams p;
        p.resolutionM = 0.1;
        auto mapper = makeMapper(a, p);
        mapDrive(*mapper, prof, straightDrive(0, -1, 0, 1, 0.0, 10));
        const MapSnapshot all = mapper->snapshot();
        const MapSnapshot part = mapper->snapshot(Mapper::Occupancy | Mapper::Directions, {30, -5, 45, 7});
        ASSERT_EQ(part.originX, 30);
        ASSERT_EQ(part.originY, -5);
        ASSERT_EQ(part.width, 16);
        ASSERT_EQ(part.height, 13);
        for (int row = 0; row < part.height; ++row)
            for (int col = 0; col < part.width; ++col) {
                const std::size_t j = all.index(col + part.originX - all.originX, row + part.originY - all.originY);
                ASSERT_EQ(part.occupancy[part.index(col, row)], all.occupancy[j]);
                ASSERT_EQ(part.directions[part.index(col, row)], all.directions[j]);
            }
        EXPECT_TRUE(part.normalX.empty());
        EXPECT_EQ(mapper->snapshot(Mapper::All, {10000, 10000, 10010, 10010}).cells(), 0u);
        // Clipped to the map.
        const MapSnapshot big = mapper->snapshot(Mapper::Occupancy, {-100000, -100000, 100000, 100000});
        EXPECT_EQ(big.cells(), all.cells());
    }
}
