// The engine shared between its writer (the mapping thread) and a live view: a growth copied
// aside equals one made in place, readers go before the writer's next measurement, several
// regions come from one state, and readers see whole measurements while the map grows.

#include "synthetic.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <thread>

using namespace radar::mapping;
using namespace radar::mapping::test;

TEST(MapGrid, AGrownCopyEqualsGrowingInPlaceAndLeavesTheSourceAlone)
{
    MapGrid g(0.05, 64, MapGrid::All, 0.5f);
    g.ensure({3, 5, 10, 70});
    const std::size_t at = g.index(10, 70);
    g.occupancy()[at] = 0.9f;
    g.normalX()[at] = 0.6f;
    g.normalY()[at] = -0.8f;
    g.aMax()[at] = -40.0f;
    g.scanned()[at] = 5;
    g.pMin()[at] = 0.2f;
    const MapGrid source = g;

    const CellBox box{-1, -200, 5, 5};
    const MapGrid copy = g.grownTo(box);
    EXPECT_EQ(g.width(), source.width()) << "the source is only read";
    EXPECT_EQ(g.occupancy(), source.occupancy());
    MapGrid inPlace = g;
    ASSERT_TRUE(inPlace.ensure(box));
    EXPECT_EQ(copy.originX(), inPlace.originX());
    EXPECT_EQ(copy.originY(), inPlace.originY());
    EXPECT_EQ(copy.width(), inPlace.width());
    EXPECT_EQ(copy.height(), inPlace.height());
    EXPECT_EQ(copy.occupancy(), inPlace.occupancy());
    EXPECT_EQ(copy.normalX(), inPlace.normalX());
    EXPECT_EQ(copy.normalY(), inPlace.normalY());
    EXPECT_EQ(copy.aMax(), inPlace.aMax());
    EXPECT_EQ(copy.scanned(), inPlace.scanned());
    EXPECT_EQ(copy.pMin(), inPlace.pMin());
    EXPECT_EQ(copy.occupancy()[copy.index(10, 70)], 0.9f);
    EXPECT_EQ(copy.pMin()[copy.index(10, 70)], 0.2f);
    EXPECT_EQ(copy.aMax()[copy.index(-64, -256)], MapGrid::kNoReturn);

    // A box already covered: the same grid.
    const MapGrid same = g.grownTo({0, 0, 63, 127});
    EXPECT_EQ(same.width(), g.width());
    EXPECT_EQ(same.occupancy(), g.occupancy());
}

TEST(Mapper, AWaitingReaderGoesBeforeTheWritersNextMeasurement)
{
    GroundTruth truth = {wall(8.0, -10.0, 8.0, 10.0)};
    IdealProfiler prof(truth, {});
    for (const Algorithm a : {Algorithm::Radar, Algorithm::LogOdds}) {
        auto mapper = makeMapper(a, MappingParams{});
        std::vector<Measurement> ms;
        for (const SensorPose &pose : straightDrive(0, -5, 0, 5, 0.0, 100))
            ms.push_back(prof.measure(pose));
        std::atomic<bool> done{false};
        // The writer integrates back to back, as the mapping thread does in a fast drive.
        std::thread writer([&] {
            std::string e;
            for (std::size_t i = 0; !done.load(); i = (i + 1) % ms.size())
                mapper->integrate(ms[i], e);
        });
        std::uint64_t worst = 0;
        for (int i = 0; i < 200; ++i) {
            // Each read while the writer is busy: just after it finished a measurement.
            const std::uint64_t seen = mapper->measurementCount();
            while (mapper->measurementCount() == seen)
                std::this_thread::yield();
            const std::uint64_t before = mapper->measurementCount();
            const MapSnapshot s = mapper->snapshot(Mapper::Occupancy, {0, 0, 15, 15});
            worst = std::max(worst, s.measurements - before);
        }
        done = true;
        writer.join();
        // The measurement under way when the reader asked, perhaps one more that had passed
        // the readers' check just then; a plain mutex lets the writer take it again and again
        // (17 to 284 measurements in four of five runs here).
        EXPECT_LE(worst, 2u) << toString(a);
    }
}

TEST(Mapper, SeveralRegionsComeFromOneState)
{
    GroundTruth truth = {wall(8.0, -10.0, 8.0, 10.0)};
    IdealProfiler prof(truth, {});
    auto mapper = makeMapper(Algorithm::Radar, MappingParams{});
    std::vector<Measurement> ms;
    for (const SensorPose &p : straightDrive(0, -5, 0, 5, 0.0, 120))
        ms.push_back(prof.measure(p));
    std::string error;
    for (std::size_t i = 0; i < 60; ++i)
        ASSERT_TRUE(mapper->integrate(ms[i], error)) << error;
    const std::vector<CellBox> regions = {{0, -64, 63, -1}, {128, 0, 191, 63}, {140, -30, 170, 30}};
    const std::vector<MapSnapshot> many = mapper->snapshots(Mapper::Occupancy | Mapper::Directions, regions);
    ASSERT_EQ(many.size(), regions.size());
    for (std::size_t i = 0; i < regions.size(); ++i) {
        const MapSnapshot one = mapper->snapshot(Mapper::Occupancy | Mapper::Directions, regions[i]);
        EXPECT_EQ(many[i].originX, one.originX);
        EXPECT_EQ(many[i].width, one.width);
        EXPECT_EQ(many[i].occupancy, one.occupancy);
        EXPECT_EQ(many[i].directions, one.directions);
    }
    std::atomic<bool> done{false};
    std::thread writer([&] {
        std::string e;
        for (std::size_t i = 60; i < ms.size(); ++i)
            mapper->integrate(ms[i], e);
        done = true;
    });
    bool oneVersion = true;
    do {
        const std::vector<MapSnapshot> s = mapper->snapshots(Mapper::Occupancy, regions);
        oneVersion = oneVersion && s[0].version == s[1].version && s[1].version == s[2].version;
    } while (!done.load());
    writer.join();
    EXPECT_TRUE(oneVersion);
}

TEST(Mapper, ReadersSeeWholeMeasurementsWhileTheMapGrows)
{
    GroundTruth truth = {wall(-20.0, 3.0, 60.0, 3.0)};
    IdealProfiler prof(truth, {});
    auto mapper = makeMapper(Algorithm::Radar, MappingParams{});
    std::vector<Measurement> ms;
    // Along the wall and out of the first tiles again and again: the arrays grow under the reader.
    for (const SensorPose &p : straightDrive(0, 0, 40, 0, 90.0, 200))
        ms.push_back(prof.measure(p));
    std::atomic<bool> done{false};
    std::atomic<int> reads{0};
    bool consistent = true;
    int sizesSeen = 0;
    std::thread reader([&] {
        std::size_t lastCells = 0;
        do {
            const MapSnapshot s = mapper->snapshot(Mapper::Occupancy | Mapper::Directions | Mapper::Trajectory);
            consistent = consistent && s.trajectory.size() == s.measurements && s.occupancy.size() == s.cells()
                         && s.directions.size() == s.cells();
            if (s.cells() != lastCells)
                ++sizesSeen;
            lastCells = s.cells();
            ++reads;
        } while (!done.load());
    });
    std::string error;
    for (std::size_t i = 0; i < ms.size(); ++i) {
        ASSERT_TRUE(mapper->integrate(ms[i], error)) << error;
        // Now and then the reader's turn for sure, so it sees the map at several sizes.
        if (i % 10 == 0)
            for (const int r = reads.load(); reads.load() < r + 2;)
                std::this_thread::yield();
    }
    done = true;
    reader.join();
    EXPECT_TRUE(consistent);
    EXPECT_GT(sizesSeen, 3) << "the reader saw the map grow";
    EXPECT_EQ(mapper->measurementCount(), 200u);
}
