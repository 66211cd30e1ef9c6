// The per-cell update of eqs. 5.4-5.6, normals (5.1.1) and confidence limiting (5.1.2), both
// as rules and end to end through the engine.

#include "fastpow.h"
#include "synthetic.h"
#include "updaterules.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <numbers>
#include <thread>

using namespace radar::mapping;
using namespace radar::mapping::test;

TEST(UpdateRules, Equations54And56ByHand)
{
    // upd = 0.8 / (0.8 * 0.5 + 0.35 * 0.5) = 0.8 / 0.575
    EXPECT_NEAR(updateFactor(0.5, 0.8, 0.35), 1.3913043478, 1e-9);
    EXPECT_NEAR(weightedUpdate(0.5, 0.8, 0.35, 1.0), 0.5 * 0.8 / 0.575, 1e-12); // plain Bayes (2.3)
    EXPECT_NEAR(weightedUpdate(0.5, 0.8, 0.35, 0.5), 0.5 * std::sqrt(0.8 / 0.575), 1e-12);
    // Free: 0.4 / (0.4 * 0.3 + 0.55 * 0.7) at p = 0.3
    EXPECT_NEAR(updateFactor(0.3, 0.4, 0.55), 0.4 / 0.505, 1e-12);
    // Zero weight multiplies by one.
    EXPECT_DOUBLE_EQ(weightedUpdate(0.37, 0.8, 0.35, 0.0), 0.37);
    // Equal terms (behind the last obstacle) change nothing whatever the weight.
    EXPECT_DOUBLE_EQ(weightedUpdate(0.37, 0.5, 0.5, 1.0), 0.37);
}

TEST(UpdateRules, NormalWeightIsAboutAThirdAtTheBeamWidth)
{
    const double c26 = std::cos(26.0 * std::numbers::pi / 180.0);
    EXPECT_NEAR(normalWeight(c26, 10), std::pow(0.898794, 10), 1e-5);
    EXPECT_NEAR(normalWeight(c26, 10), 0.3437, 1e-3); // "approximately 1/3 at 26 deg"
    EXPECT_DOUBLE_EQ(normalWeight(0.0, 10), 0.0);
    EXPECT_DOUBLE_EQ(normalWeight(-1.0, 10), 1.0);
}

TEST(UpdateRules, ConfidenceBoundFallsWithScannedDirections)
{
    EXPECT_DOUBLE_EQ(pMinForBins(0, 14, 0.02), 0.0);
    EXPECT_NEAR(pMinForBins(1, 14, 0.02), 0.5 - 0.48 / 14, 1e-15);
    EXPECT_NEAR(pMinForBins(7, 14, 0.02), 0.26, 1e-15);
    EXPECT_NEAR(pMinForBins(14, 14, 0.02), 0.02, 1e-15);
}

TEST(FastMath, MatchesStdPowOverTheUpdateRange)
{
    double worst = 0;
    for (double x = 0.05; x < 8.0; x *= 1.013)
        for (double w = 0.0; w <= 1.0; w += 0.037)
            worst = std::max(worst, std::abs(fastPow(x, w) / std::pow(x, w) - 1.0));
    EXPECT_LT(worst, 1e-7);
    double worstF = 0;
    for (double x = 0.05; x < 8.0; x *= 1.013)
        for (double w = 0.0; w <= 1.0; w += 0.037)
            worstF = std::max(worstF, std::abs(double(fastPowF(float(x), float(w))) / std::pow(x, w) - 1.0));
    EXPECT_LT(worstF, 2e-6);
    EXPECT_NEAR(fastLog2(0.001), std::log2(0.001), 1e-8);
    EXPECT_NEAR(fastExp2(-9.3), std::exp2(-9.3), 1e-12);
}

namespace {

MappingParams fine()
{
    MappingParams p;
    p.resolutionM = 0.1;
    return p;
}

} // namespace

TEST(RadarMapper, FirstHitSetsFullWeightBayesUpdate)
{
    // One measurement on an empty map: every cell's normal is set by this very return, so
    // phi = 0 and w is the range term alone; p = 0.5 * upd^w with upd from the table.
    GroundTruth truth = {wall(6.0, -4.0, 6.0, 4.0)};
    IdealProfiler prof(truth, {});
    auto mapper = makeMapper(Algorithm::Radar, fine());
    std::string error;
    const Measurement m = prof.measure({0.0, 0.0, 1.0, 0.0});
    ASSERT_TRUE(mapper->integrate(m, error)) << error;
    ProfileInterpreter in(fine());
    in.interpret(m.db, m.binM);
    const MapSnapshot s = mapper->snapshot();
    // Cell centre (3.05, 0.05): along-boresight 3.05 m, line range 3.05 / (sin h / h).
    const double h = 13.0 * std::numbers::pi / 180.0;
    const double r = 3.05 * h / std::sin(h);
    const int k = int((r - in.rStart()) / in.step() + 0.5);
    const double w = rangeWeight(fine(), r);
    const double expected = std::max(weightedUpdate(0.5, in.pMO()[k], in.pMF()[k], w), pMinForBins(1, 14, 0.02));
    EXPECT_NEAR(occupancyAt(s, 3.05, 0.05), expected, 1e-5);
    // At the wall the echo is a target: p rises.
    EXPECT_GT(occupancyAt(s, 6.05, 0.05), 0.55);
}

TEST(RadarMapper, BehindTheLastObstacleThereIsNoInformation)
{
    GroundTruth truth = {wall(5.0, -6.0, 5.0, 6.0)};
    IdealProfiler prof(truth, {});
    auto mapper = makeMapper(Algorithm::Radar, fine());
    mapDrive(*mapper, prof, straightDrive(0, -1, 0, 1, 0.0, 20));
    const MapSnapshot s = mapper->snapshot();
    for (double x = 6.0; x < 12.0; x += 0.5) {
        bool seen = true;
        EXPECT_FLOAT_EQ(occupancyAt(s, x, 0.05, &seen), 0.5f) << x;
        EXPECT_FALSE(seen) << x;
    }
    EXPECT_GT(occupancyAt(s, 5.05, 0.05), 0.65f);
    EXPECT_LT(occupancyAt(s, 2.55, 0.05), 0.5f);
}

TEST(RadarMapper, ZeroWeightChangesNothing)
{
    // The wall's cells get their normal (-1, 0) from a perpendicular look; a look along the
    // wall from its end then meets them at phi ~ 90 deg: |cos phi|^10 ~ 0, no change.
    GroundTruth truth = {wall(5.0, -3.0, 5.0, 3.0)};
    IdealProfiler prof(truth, {});
    auto mapper = makeMapper(Algorithm::Radar, fine());
    // Sensor at each wall cell's centre height: every cell's strongest return comes straight on.
    std::vector<SensorPose> along;
    for (int k = 0; k < 20; ++k)
        along.push_back({0.0, -0.95 + 0.1 * k, 1.0, 0.0});
    mapDrive(*mapper, prof, along);
    const MapSnapshot before = mapper->snapshot();
    mapDrive(*mapper, prof, {{5.05, -6.0, 1.0, 90.0}});
    const MapSnapshot after = mapper->snapshot();
    int checked = 0;
    for (int row = 0; row < before.height; ++row)
        for (int col = 0; col < before.width; ++col) {
            const std::size_t i = before.index(col, row);
            if (!before.observed(i))
                continue;
            const double dx = before.cellCentreX(col) - 5.05, dy = before.cellCentreY(row) + 6.0;
            const double cosPhi = std::abs(before.normalX[i] * dx + before.normalY[i] * dy) / std::hypot(dx, dy);
            if (normalWeight(cosPhi, 10) > 1e-30) {
                continue;
            }
            const int c2 = col + before.originX - after.originX, r2 = row + before.originY - after.originY;
            const std::size_t j = after.index(c2, r2);
            if (after.aMax[j] != before.aMax[i])
                continue; // a stronger return moved the normal: not a zero-weight cell any more
            EXPECT_EQ(after.occupancy[j], before.occupancy[i]);
            ++checked;
        }
    EXPECT_GE(checked, 3);
}

TEST(RadarMapper, ConfidenceLimitingKeepsPAbovePMin)
{
    // An empty world seen over and over from one place: plain Bayes would drive p to zero,
    // the bound keeps each cell at p_min of its one scanned direction.
    const GroundTruth none;
    IdealProfiler prof(none, {});
    auto mapper = makeMapper(Algorithm::Radar, fine());
    mapDrive(*mapper, prof, std::vector<SensorPose>(30, SensorPose{0.0, 0.0, 1.0, 30.0}));
    const MapSnapshot s = mapper->snapshot();
    int atBound = 0, observed = 0;
    for (std::size_t i = 0; i < s.cells(); ++i) {
        if (!s.observed(i))
            continue;
        ++observed;
        const double bound = pMinForBins(s.directions[i], s.directionBins, 0.02);
        EXPECT_EQ(s.pMin[i], float(bound));
        EXPECT_GE(s.occupancy[i], s.pMin[i]);
        atBound += s.occupancy[i] == s.pMin[i];
    }
    EXPECT_GT(observed, 1000);
    EXPECT_GT(atBound, observed / 2);

    MappingParams off = fine();
    off.useConfidenceLimit = false;
    auto unbounded = makeMapper(Algorithm::Radar, off);
    IdealProfiler prof2(none, {});
    mapDrive(*unbounded, prof2, std::vector<SensorPose>(30, SensorPose{0.0, 0.0, 1.0, 30.0}));
    const MapSnapshot u = unbounded->snapshot();
    EXPECT_LT(occupancyAt(u, 3.0 * std::cos(0.5236), 3.0 * std::sin(0.5236)), 0.01f);
}

TEST(RadarMapper, ScansFromMoreDirectionsLowerTheBound)
{
    // Circling a point scans it from every direction bin.
    const GroundTruth none;
    IdealProfiler prof(none, {});
    auto mapper = makeMapper(Algorithm::Radar, fine());
    std::vector<SensorPose> ring;
    for (int a = 0; a < 360; a += 5) {
        const double t = a * std::numbers::pi / 180.0;
        ring.push_back({5.05 + 4.0 * std::cos(t), 5.05 + 4.0 * std::sin(t), 1.0, a + 180.0});
    }
    mapDrive(*mapper, prof, ring);
    const MapSnapshot s = mapper->snapshot();
    const std::size_t centre = s.index(int(std::floor(5.05 / 0.1)) - s.originX, int(std::floor(5.05 / 0.1)) - s.originY);
    EXPECT_EQ(s.directions[centre], 14);
    EXPECT_NEAR(s.pMin[centre], 0.02, 1e-7);
    EXPECT_LT(s.occupancy[centre], 0.1);
}

TEST(Mapper, BadMeasurementsChangeNothing)
{
    auto mapper = makeMapper(Algorithm::Radar, fine());
    std::string error;
    Measurement m;
    m.binM = 0.2;
    m.db.assign(100, -60.0f);
    m.pose.x = std::nan("");
    EXPECT_FALSE(mapper->integrate(m, error));
    EXPECT_NE(error.find("pose"), std::string::npos);
    m.pose.x = 0;
    m.binM = 0;
    EXPECT_FALSE(mapper->integrate(m, error));
    EXPECT_NE(error.find("bin size"), std::string::npos);
    m.binM = 0.2;
    m.db[7] = std::numeric_limits<float>::infinity();
    EXPECT_FALSE(mapper->integrate(m, error));
    EXPECT_NE(error.find("bin 7"), std::string::npos);
    EXPECT_EQ(mapper->measurementCount(), 0u);
    EXPECT_EQ(mapper->snapshot().cells(), 0u);
    // A pose far from the mapped area would need a map beyond the memory limit: refused.
    MappingParams small = fine();
    small.maxMapMB = 50;
    auto limited = makeMapper(Algorithm::Radar, small);
    m.db[7] = -60.0f;
    m.pose = {0.0, 0.0, 1.0, 0.0};
    ASSERT_TRUE(limited->integrate(m, error)) << error;
    const MapSnapshot before = limited->snapshot();
    m.pose = {900.0, 900.0, 1.0, 0.0};
    EXPECT_FALSE(limited->integrate(m, error));
    EXPECT_NE(error.find("maxMapMB"), std::string::npos) << error;
    const MapSnapshot after = limited->snapshot();
    EXPECT_EQ(after.cells(), before.cells());
    EXPECT_EQ(after.occupancy, before.occupancy);
    EXPECT_EQ(limited->measurementCount(), 1u);
    MappingParams bad;
    bad.resolutionM = 0;
    EXPECT_THROW(makeMapper(Algorithm::Radar, bad), std::invalid_argument);
}

TEST(Mapper, ReadersSeeWholeMeasurementsWhileTheEngineUpdates)
{
    GroundTruth truth = {wall(8.0, -10.0, 8.0, 10.0)};
    IdealProfiler prof(truth, {});
    auto mapper = makeMapper(Algorithm::Radar, fine());
    std::vector<Measurement> ms;
    for (const SensorPose &p : straightDrive(0, -5, 0, 5, 0.0, 200))
        ms.push_back(prof.measure(p));
    std::atomic<bool> done{false}, started{false};
    int snapshots = 0;
    bool consistent = true;
    std::thread reader([&] {
        std::uint64_t last = 0;
        do {
            const MapSnapshot s = mapper->snapshot();
            consistent = consistent && s.trajectory.size() == s.measurements && s.version >= last
                         && s.occupancy.size() == s.cells() && s.directions.size() == s.cells();
            last = s.version;
            ++snapshots;
            started = true;
        } while (!done.load());
    });
    while (!started.load())
        std::this_thread::yield();
    std::string error;
    for (const Measurement &m : ms)
        ASSERT_TRUE(mapper->integrate(m, error));
    done = true;
    reader.join();
    EXPECT_TRUE(consistent);
    EXPECT_GT(snapshots, 0);
    EXPECT_EQ(mapper->measurementCount(), 200u);
}

TEST(Measurement, FromSpectrumFrameAddsSweeperAndPanToTheHeading)
{
    radar::Frame f;
    f.seq = 9;
    f.kind = radar::FrameKind::Spectrum;
    f.spectrumDb = {-60.0f, -50.0f};
    f.pose.x = 1.5f;
    f.pose.y = -2.0f;
    f.pose.z = 1.2f;
    f.pose.headingDeg = 90.0f;
    f.sweeperDeg = 10.0f;
    f.panDeg = -4.0f;
    std::string error;
    const auto m = measurementFromFrame(f, 0.2, error);
    ASSERT_TRUE(m) << error;
    EXPECT_DOUBLE_EQ(m->pose.headingDeg, 96.0);
    EXPECT_DOUBLE_EQ(m->pose.x, 1.5);
    EXPECT_EQ(m->db, f.spectrumDb);
    EXPECT_DOUBLE_EQ(m->binM, 0.2);
    EXPECT_FALSE(measurementFromFrame(f, 0.0, error));
    EXPECT_NE(error.find("bin size"), std::string::npos);
    f.pose.headingDeg = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(measurementFromFrame(f, 0.2, error));
    EXPECT_NE(error.find("frame 9 has no pose"), std::string::npos) << error;
    f.kind = radar::FrameKind::If;
    EXPECT_FALSE(measurementFromFrame(f, 0.2, error));
    EXPECT_NE(error.find("not a spectrum frame"), std::string::npos) << error;
}
