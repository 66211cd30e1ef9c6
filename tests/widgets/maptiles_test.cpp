// Tile invalidation: the view redraws only the tiles the engine reports as changed, and what it
// draws that way equals a picture drawn from scratch.

#include "mapfixture.h"
#include "mappersource.h"
#include "mapviewmodel.h"
#include "snapshotsource.h"
#include "tilelog.h"

#include <gtest/gtest.h>

#include <limits>
#include <set>
#include <utility>

using namespace radar;
using namespace radar::widgets;
using namespace radar::widgets::test;

namespace {

std::set<std::pair<int, int>> tilesOf(const mapping::MapChanges &c)
{
    std::set<std::pair<int, int>> out;
    for (const auto &t : c.tiles)
        out.insert({t.x0 / c.tileCells, t.y0 / c.tileCells});
    return out;
}

// Tiles (world tile indices) in which any cell differs between two whole-map snapshots.
std::set<std::pair<int, int>> differingTiles(const mapping::MapSnapshot &a, const mapping::MapSnapshot &b, int tile)
{
    std::set<std::pair<int, int>> out;
    for (int row = 0; row < b.height; ++row)
        for (int col = 0; col < b.width; ++col) {
            const int cx = b.originX + col, cy = b.originY + row;
            const int ac = cx - a.originX, ar = cy - a.originY;
            const bool inA = ac >= 0 && ar >= 0 && ac < a.width && ar < a.height;
            const std::size_t j = b.index(col, row);
            const float pa = inA ? a.occupancy[a.index(ac, ar)] : 0.5f;
            const int da = inA ? a.directions[a.index(ac, ar)] : 0;
            if (pa != b.occupancy[j] || da != b.directions[j])
                out.insert({cx / tile - (cx < 0 && cx % tile ? 1 : 0), cy / tile - (cy < 0 && cy % tile ? 1 : 0)});
        }
    return out;
}

void expectSameImages(const MapTileCache &a, const MapTileCache &b)
{
    ASSERT_EQ(a.bounds().x0, b.bounds().x0);
    ASSERT_EQ(a.bounds().y1, b.bounds().y1);
    ASSERT_EQ(a.occupancy().size(), b.occupancy().size());
    EXPECT_TRUE(a.occupancy() == b.occupancy());
    EXPECT_TRUE(a.pMin() == b.pMin());
    EXPECT_TRUE(a.scanned() == b.scanned());
}

} // namespace

TEST(TileLog, StampsFollowTheirWorldTilesThroughGrowth)
{
    mapping::MapGrid grid(0.05, 64, mapping::MapGrid::Occupancy, 0.5f);
    mapping::TileLog log(64);
    grid.ensure({0, 0, 10, 10});
    log.follow(grid);
    log.mark({5, 5, 70, 6}, 1); // tiles (0,0) and (1,0), clipped to the one-tile map: (0,0)
    EXPECT_EQ(log.since(0, 1).tiles.size(), 1u);
    grid.ensure({-100, -1, 200, 130}); // grows west, south, east and north
    log.follow(grid);
    log.mark({-100, 128, -100, 128}, 2); // tile (-2, 2)
    const mapping::MapChanges all = log.since(0, 2);
    EXPECT_EQ(all.bounds.x0, -128);
    EXPECT_EQ(all.bounds.y0, -64);
    EXPECT_EQ(all.bounds.x1, 255);
    EXPECT_EQ(all.bounds.y1, 191);
    EXPECT_EQ(tilesOf(all), (std::set<std::pair<int, int>>{{0, 0}, {-2, 2}}));
    EXPECT_EQ(tilesOf(log.since(1, 2)), (std::set<std::pair<int, int>>{{-2, 2}}));
    EXPECT_TRUE(log.since(2, 2).tiles.empty());
}

TEST(MapTiles, OneMeasurementRedrawsOnlyTheTilesItChanged)
{
    auto mapper = hallMapper(200);
    auto counting = std::make_shared<CountingSource>(std::make_shared<MapperSource>(mapper));
    MapViewModel model;
    model.setSource(counting);
    ASSERT_TRUE(model.poll());
    const std::size_t total = model.lastPollTiles();
    const mapping::CellBox b = model.tiles().bounds();
    const std::size_t allTiles = std::size_t(b.x1 - b.x0 + 1) / 64 * std::size_t(b.y1 - b.y0 + 1) / 64;
    EXPECT_GT(total, 10u);
    EXPECT_LE(total, allTiles);

    const mapping::MapSnapshot before = mapper->snapshot();
    mapHall(*mapper, 200, 1, 400);
    const mapping::MapSnapshot after = mapper->snapshot();
    const auto reported = tilesOf(mapper->changesSince(before.version));
    const auto changed = differingTiles(before, after, 64);
    ASSERT_FALSE(changed.empty());
    for (const auto &t : changed)
        EXPECT_TRUE(reported.count(t)) << "changed tile " << t.first << "," << t.second << " not reported";

    counting->snapshots = 0;
    const std::uint64_t drawnBefore = model.tiles().tilesDrawn();
    ASSERT_TRUE(model.poll());
    EXPECT_EQ(model.lastPollTiles(), reported.size());
    EXPECT_EQ(model.tiles().tilesDrawn() - drawnBefore, reported.size());
    EXPECT_EQ(counting->snapshots, int(reported.size())); // one copy per changed tile, nothing else
    EXPECT_LT(reported.size(), total / 2);

    // Nothing new: no tile, no copy, nothing to repaint.
    counting->snapshots = 0;
    EXPECT_FALSE(model.poll());
    EXPECT_EQ(model.lastPollTiles(), 0u);
    EXPECT_EQ(counting->snapshots, 0);
}

TEST(MapTiles, IncrementalPictureEqualsOneDrawnFromScratchThroughGrowth)
{
    std::shared_ptr<mapping::Mapper> mapper = mapping::makeMapper(mapping::Algorithm::Radar, {});
    MapViewModel live;
    live.setSource(std::make_shared<MapperSource>(mapper));
    mapping::CellBox first;
    for (int i = 0; i < 300; i += 15) { // the drive leaves the first bounds several times
        mapHall(*mapper, i, 15, 300);
        live.poll();
        if (first.empty())
            first = live.tiles().bounds();
    }
    const mapping::CellBox grown = live.tiles().bounds();
    EXPECT_TRUE(grown.x1 > first.x1 || grown.y1 > first.y1 || grown.x0 < first.x0 || grown.y0 < first.y0);
    MapViewModel fresh;
    fresh.setSource(std::make_shared<MapperSource>(mapper));
    fresh.poll();
    expectSameImages(live.tiles(), fresh.tiles());
    EXPECT_LT(fresh.tiles().tilesDrawn(), live.tiles().tilesDrawn());
}

TEST(MapTiles, AFixedSnapshotIsDrawnOnceInAlignedTiles)
{
    auto s = std::make_shared<mapping::MapSnapshot>(blankSnapshot(-10, 5, 130, 70));
    // Cells: x -10..119 -> tiles -1..1; y 5..74 -> tiles 0..1.
    auto counting = std::make_shared<CountingSource>(std::make_shared<SnapshotSource>(s));
    MapViewModel model;
    model.setSource(counting);
    ASSERT_TRUE(model.poll());
    EXPECT_EQ(model.lastPollTiles(), 6u);
    EXPECT_EQ(model.tiles().bounds().x0, -64);
    EXPECT_EQ(model.tiles().bounds().y1, 127);
    EXPECT_FALSE(model.poll());
    EXPECT_EQ(counting->snapshots, 6);
}

TEST(MapTiles, ABudgetSpreadsTheRedrawOverPollsAndEndsWithTheSamePicture)
{
    auto mapper = hallMapper(200);
    auto counting = std::make_shared<CountingSource>(std::make_shared<MapperSource>(mapper));
    MapViewModel budgeted;
    budgeted.setSource(counting);
    const PollBudget budget{5, std::numeric_limits<double>::infinity()};
    ASSERT_TRUE(budgeted.poll(budget));
    EXPECT_EQ(budgeted.lastPollTiles(), 5u);
    const std::size_t left = budgeted.pendingTiles();
    ASSERT_GT(left, 5u) << "the hall has more changed tiles than one budget";
    EXPECT_TRUE(budgeted.hasMap()) << "the bounds are known from the first poll";

    // New measurements meanwhile: their tiles join the queue once, however often they change.
    mapHall(*mapper, 200, 20, 400);
    int polls = 1;
    while (budgeted.pendingTiles() > 0 || budgeted.shownVersion() != mapper->version()) {
        ASSERT_TRUE(budgeted.poll(budget));
        EXPECT_LE(budgeted.lastPollTiles(), 5u);
        ASSERT_LT(++polls, 1000);
    }
    EXPECT_FALSE(budgeted.poll(budget)) << "nothing left, nothing new";

    MapViewModel whole;
    whole.setSource(std::make_shared<MapperSource>(mapper));
    ASSERT_TRUE(whole.poll());
    EXPECT_EQ(whole.pendingTiles(), 0u) << "no budget: everything in one poll";
    expectSameImages(budgeted.tiles(), whole.tiles());
    EXPECT_GE(polls, int(left / 5));
}

TEST(MapTiles, ATimeBudgetStopsAfterTheChunkThatSpentIt)
{
    auto mapper = hallMapper(200);
    MapViewModel model;
    model.setSource(std::make_shared<MapperSource>(mapper));
    // No time at all: one chunk (16 tiles) is drawn, so a slow machine still makes progress.
    ASSERT_TRUE(model.poll({SIZE_MAX, 0.0}));
    EXPECT_EQ(model.lastPollTiles(), 16u);
    EXPECT_GT(model.pendingTiles(), 0u);
}
