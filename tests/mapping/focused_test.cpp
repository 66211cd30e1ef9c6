// The focused algorithm, part by part against hand-computed cases: the bearing of a point
// target from a simulated sweep, free space behind a wall, the rate limit of a turn in place,
// level weighting, range weighting, misses at grazing angles and behind walls the map holds,
// and a drive along a wall that never answers. The wall bridge: wallbridge_test.cpp.

#include "derivedparams.h"
#include "echobearing.h"
#include "focusedmapper.h"
#include "ifprocessor.h"
#include "mapquality.h"
#include "radarconfig.h"
#include "scene.h"
#include "simulator.h"
#include "synthetic.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <numbers>

using namespace radar;
using namespace radar::mapping;
using namespace radar::mapping::test;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The simulator's measurement of one reflector from `pose` (per-ramp processing, as radar-map).
class ReflectorSweep {
public:
    ReflectorSweep(double rx, double ry)
        : ReflectorSweep(R"("reflectors": [{"position": [)" + std::to_string(rx) + ", " + std::to_string(ry)
                         + R"(, 1.0], "rcs_dbsm": 5}])")
    {
    }
    // Any scene content (walls, reflectors) around a sensor at 1 m height.
    explicit ReflectorSweep(const std::string &items)
    {
        const std::string json = R"({"format": "radar-scene/1", "name": "sweep", "seed": 2,
            "sensor": {"position": [0, 0, 1.0]}, )" + items + "}";
        std::string error;
        EXPECT_TRUE(sim::parseSceneText(json, m_scene, error)) << error;
        m_sim = std::make_unique<sim::Simulator>(m_scene);
        m_config.processing.ramps = RampProcessing::PerRamp;
        m_derived = derive(m_config);
        m_processor = std::make_unique<IfProcessor>(m_config);
    }
    Measurement measure(const SensorPose &pose, double t)
    {
        sim::SensorState s;
        s.x = pose.x;
        s.y = pose.y;
        s.z = 1.0;
        s.headingDeg = pose.headingDeg;
        m_sim->acquire(m_config, m_derived, t, s, m_codes);
        const Spectrum &spectrum = m_processor->process(m_codes);
        return {pose, spectrum.db, spectrum.binM};
    }

private:
    sim::Scene m_scene;
    std::unique_ptr<sim::Simulator> m_sim;
    RadarConfig m_config;
    DerivedParams m_derived;
    std::unique_ptr<IfProcessor> m_processor;
    std::vector<std::int16_t> m_codes;
};

// World bearing (degrees) of the last placed echo nearest range r.
double placedBearingDeg(const FocusedMapper &mapper, const SensorPose &pose, double r, bool &found)
{
    found = false;
    double best = 1e9, out = 0;
    for (const FocusedMapper::Placed &p : mapper.lastPlaced())
        if (std::abs(p.rangeM - r) < best) {
            best = std::abs(p.rangeM - r);
            out = pose.headingDeg + p.bearingRad / kDeg;
            found = best < 0.3;
        }
    return out;
}

} // namespace

TEST(EchoBearing, BeamPatternIsHalfPowerAtTheHalfWidth)
{
    EXPECT_DOUBLE_EQ(beamPatternDb(0.0, 0.2269), 0.0);
    EXPECT_NEAR(beamPatternDb(0.2269, 0.2269), -3.0103, 1e-9);
    EXPECT_NEAR(beamPatternDb(-2 * 0.2269, 0.2269), -12.041, 1e-3);
}

TEST(EchoBearing, FitsATargetOnEitherSideOfTheBoresight)
{
    // Hand-made views of a point at 5 m, bearing 0, read exactly by the beam pattern: a floor
    // of -60 dB and the point's bin at -20 dB + G(offset). Views every 2 deg from `from` to the
    // current heading, which is 6 deg to one side or the other: the fit must find bearing 0
    // (offset -6 or +6 deg from the boresight) on both sides, not the boresight.
    const double binM = 0.05, r = 5.0, h = 13.0 * kDeg;
    auto profile = [&](double headingDeg) {
        std::vector<float> db(600, -60.0f);
        const int bin = static_cast<int>(std::lround(r / binM));
        db[bin] = static_cast<float>(-20.0 + beamPatternDb(-headingDeg * kDeg, h));
        return db;
    };
    for (double sign : {1.0, -1.0}) {
        ViewHistory history(48, 1.0 * kDeg, 0.02);
        for (double heading = sign * 20.0; sign * heading > 6.5; heading -= sign * 2.0)
            history.offer({0, 0, 1, heading}, profile(heading), binM, 16, 500);
        const SensorPose now{0, 0, 1, sign * 6.0};
        std::vector<double> scores;
        const BearingFit fit = fitBearing(history, now, r, -20.0 + beamPatternDb(-now.headingDeg * kDeg, h), BearingOptions{}, scores);
        EXPECT_NEAR(fit.bearingRad / kDeg, -sign * 6.0, 0.5) << "boresight at " << now.headingDeg;
        EXPECT_FALSE(fit.atEdge);
        EXPECT_EQ(fit.views, 8); // the views at 20, 18, ..., 8 deg and the current one
        // They saw the point at offsets from 20 to 6 deg: 14 deg of the pattern, more than the
        // half width the mapper asks for before it places an echo off the boresight.
        EXPECT_NEAR(fit.spreadRad / kDeg, 14.0, 0.01);
    }
    // Only the last three of those views: 4 deg of the pattern's top, too little to place.
    ViewHistory few(48, 1.0 * kDeg, 0.02);
    for (double heading : {12.0, 10.0, 8.0})
        few.offer({0, 0, 1, heading}, profile(heading), binM, 16, 500);
    std::vector<double> scores;
    const BearingFit fit = fitBearing(few, {0, 0, 1, 6.0}, r, -20.0 + beamPatternDb(-6.0 * kDeg, h), BearingOptions{}, scores);
    EXPECT_EQ(fit.views, 4);
    EXPECT_NEAR(fit.spreadRad / kDeg, 6.0, 0.01);
}

TEST(EchoBearing, PointTargetBearingFromASimulatedSweepWithin1Deg)
{
    // A reflector at 14.04 deg, 4.12 m; the beam sweeps across it at 20 deg/s, 250 frames/s,
    // both ways. Each echo seen near the boresight (where it is detected well) is placed
    // at the bearing where its level peaks, within 1 deg, though the beam is 26 deg wide.
    const double truth = std::atan2(1.0, 4.0) / kDeg;
    for (int dir : {1, -1}) {
        ReflectorSweep sweep(4.0, 1.0);
        FocusedMapper mapper(MappingParams{});
        std::string error;
        int checked = 0;
        double worst = 0;
        for (int i = 0; i <= 500; ++i) {
            const double heading = truth - dir * 20.0 + dir * 40.0 * i / 500.0;
            const SensorPose pose{0.0, 0.0, 1.0, heading};
            ASSERT_TRUE(mapper.integrate(sweep.measure(pose, i / 250.0), error)) << error;
            bool found = false;
            const double b = placedBearingDeg(mapper, pose, std::hypot(4.0, 1.0), found);
            // While the beam approaches it (the next test checks it on both sides).
            if (found && dir * (truth - heading) > 0.5 && std::abs(heading - truth) < 8.0) {
                worst = std::max(worst, std::abs(b - truth));
                ++checked;
            }
        }
        EXPECT_GT(checked, 50) << "direction " << dir;
        EXPECT_LT(worst, 1.0) << "direction " << dir;
    }
}

TEST(FocusedMapper, AWallBehindAWallStaysUnknownNotFree)
{
    // A brick wall at 3 m, a second wall at 6 m behind it, a strong far wall at 10 m that
    // shows through both. In front of the first wall the beam carves free space; behind it the
    // free evidence is bounded by what gets through (-8 dB: the bound is 0.16 of the free
    // bound), so the second wall and the space around it stay unknown (between the PGM's
    // 0.196 and 0.65), never free. The thesis' rule (5.4) frees what lies between echoes.
    const GroundTruth truth = {wall(3.0, -4.0, 3.0, 4.0), wall(6.0, -4.0, 6.0, 4.0), wall(10.0, -6.0, 10.0, 6.0, -40.0)};
    IdealProfileOptions o;
    o.jitterDb = 1.0;
    IdealProfiler prof(truth, o);
    auto mapper = makeMapper(Algorithm::Focused, MappingParams{});
    mapDrive(*mapper, prof, straightDrive(0, -1, 0, 1, 0.0, 200));
    const MapSnapshot s = mapper->snapshot();
    EXPECT_LT(occupancyAt(s, 1.5, 0.0), 0.196);             // in front of the wall: free
    EXPECT_GT(occupancyAt(s, 3.0, 0.0), 0.65);              // the wall
    for (double x : {4.5, 5.5, 6.0, 6.5})                   // behind it: not free
        EXPECT_GT(occupancyAt(s, x, 0.0), 0.196) << x;
    EXPECT_NEAR(occupancyAt(s, 4.5, 0.0), 1.0 / (1.0 + std::exp(2.0 * std::pow(10.0, -0.8))), 0.02);
}

TEST(FocusedMapper, ATurnInPlaceCountsOneViewPerStep)
{
    // The same pose a thousand times (a robot standing still at 250 frames/s) adds nothing to
    // the first view; the update weight follows how far the sensor moved or turned.
    const GroundTruth truth = {wall(4.0, -4.0, 4.0, 4.0)};
    IdealProfiler prof(truth, {});
    auto once = makeMapper(Algorithm::Focused, MappingParams{});
    auto many = makeMapper(Algorithm::Focused, MappingParams{});
    const std::vector<SensorPose> drive = straightDrive(0, -0.5, 0, 0.5, 0.0, 60);
    mapDrive(*once, prof, drive);
    mapDrive(*many, prof, drive);
    std::string error;
    for (int i = 0; i < 1000; ++i)
        ASSERT_TRUE(many->integrate(prof.measure(drive.back()), error));
    const MapSnapshot a = once->snapshot(), b = many->snapshot();
    ASSERT_EQ(a.occupancy.size(), b.occupancy.size());
    EXPECT_EQ(a.occupancy, b.occupancy);
    EXPECT_GT(occupancyAt(a, 4.0, 0.0), 0.65);
}

TEST(EchoBearing, PointTargetBearingAfterTheBoresightPassedIt)
{
    // The sweep of the test above the other way, checked on both sides of the target: the fit
    // used to pick its best candidate while scoring, so every candidate clockwise of the
    // boresight lost to the boresight's not yet computed score and a target right of the
    // boresight was put on it (errors up to 7 deg here, 17 deg at the start of the sweep).
    const double truth = std::atan2(1.0, 4.0) / kDeg;
    ReflectorSweep sweep(4.0, 1.0);
    FocusedMapper mapper(MappingParams{});
    std::string error;
    double worst = 0;
    for (int i = 0; i <= 500; ++i) {
        const double heading = truth + 20.0 - 40.0 * i / 500.0;
        const SensorPose pose{0.0, 0.0, 1.0, heading};
        ASSERT_TRUE(mapper.integrate(sweep.measure(pose, i / 250.0), error)) << error;
        bool found = false;
        const double b = placedBearingDeg(mapper, pose, std::hypot(4.0, 1.0), found);
        if (found && std::abs(heading - truth) < 8.0)
            worst = std::max(worst, std::abs(b - truth));
    }
    EXPECT_LT(worst, 1.0);
}

TEST(FocusedMapper, StrongerEchoesWeighMore)
{
    // The same wall with a 10 dB weaker echo: its level factor (level - median) /
    // focusLevelSpanDb is 10 / 200 lower.
    const std::vector<SensorPose> drive = straightDrive(0, -0.5, 0, 0.5, 0.0, 30);
    double weight[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
        GroundTruth truth = {wall(4.0, -4.0, 4.0, 4.0)};
        truth[0].reflectivityDb = k == 0 ? 0.0 : -10.0;
        IdealProfiler prof(truth, {});
        MappingParams params;
        params.focusLevelSpanDb = 200; // so that neither echo reaches the clamp at 1
        FocusedMapper mapper(params);
        std::string error;
        for (const SensorPose &p : drive) {
            ASSERT_TRUE(mapper.integrate(prof.measure(p), error));
            for (const FocusedMapper::Placed &placed : mapper.lastPlaced())
                weight[k] = std::max(weight[k], placed.level);
        }
        ASSERT_GT(weight[k], 0.0);
    }
    EXPECT_NEAR(weight[0] - weight[1], 10.0 / 200.0, 0.02); // the profiler's level moves a little less than its reflectivity
}

TEST(FocusedMapper, KeepsWallsThroughGrazingMisses)
{
    // As MapQuality.ThesisKeepsWallsTheBaselineLosesToGrazingScans: a wall seen straight on,
    // then scanned at 60 deg incidence, where it gives no echo. A miss counts by the echo a
    // surface with the cell's normal would have given (half at 13 deg): nothing at 60 deg.
    const GroundTruth truth = {wall(-2.0, 3.0, 22.0, 3.0)};
    std::vector<SensorPose> drive = straightDrive(0, 0, 20, 0, 90.0, 100);
    const std::vector<SensorPose> back = straightDrive(20, 0, 0, 0, 150.0, 400);
    drive.insert(drive.end(), back.begin(), back.end());
    IdealProfiler prof(truth, {});
    auto mapper = makeMapper(Algorithm::Focused, MappingParams{});
    mapDrive(*mapper, prof, drive);
    const MapQuality q = evaluateMap(mapper->snapshot(), truth, drive);
    EXPECT_GT(q.recall, 0.9);
    EXPECT_GT(q.precision, 0.9);
}

TEST(FocusedMapper, NamedAndParsedLikeTheOthers)
{
    ASSERT_TRUE(parseAlgorithm("focused"));
    EXPECT_EQ(*parseAlgorithm("focused"), Algorithm::Focused);
    EXPECT_EQ(toString(Algorithm::Focused), "focused");
    auto mapper = makeMapper(Algorithm::Focused, MappingParams{});
    EXPECT_EQ(mapper->algorithm(), Algorithm::Focused);
    EXPECT_EQ(mapper->snapshot().algorithm, "focused");
    MappingParams p;
    std::string error;
    EXPECT_FALSE(paramsFromJson(nlohmann::json{{"focusResidualDb", -1.0}}, p, error));
    EXPECT_NE(error.find("focusResidualDb"), std::string::npos) << error;
    EXPECT_TRUE(paramsFromJson(nlohmann::json{{"focusHistory", 16}}, p, error)) << error;
    EXPECT_EQ(p.focusHistory, 16);
    for (const char *key : {"focusBridgeM", "focusBridgeDeg", "focusBridgeFreeP", "focusRangeRefM", "focusFreeRayDeg", "focusMissRangeM",
                            "focusNoveltyAlong", "focusNoveltyAlongDeg", "focusNormalFalloff"}) {
        EXPECT_FALSE(paramsFromJson(nlohmann::json{{key, -1.0}}, p, error)) << key;
        EXPECT_NE(error.find(key), std::string::npos) << error;
    }
    EXPECT_TRUE(paramsFromJson(nlohmann::json{{"focusFreeMapWalls", false}, {"focusBridgeM", 0.0}}, p, error)) << error;
    EXPECT_FALSE(p.focusFreeMapWalls);
}

namespace {

// The ideal profile with a strong false echo (as strong as the strongest bin) added at range r.
Measurement withGhost(IdealProfiler &prof, const SensorPose &pose, double r)
{
    Measurement m = prof.measure(pose);
    const float peak = *std::max_element(m.db.begin(), m.db.end());
    for (std::size_t i = 0; i < m.db.size(); ++i)
        if (std::abs(static_cast<double>(i) * m.binM - r) <= 1.01 * m.binM)
            m.db[i] = std::max(m.db[i], peak);
    return m;
}

// The highest occupancy of the cells in [x0, x1] x [y0, y1].
float maxOccupancy(const MapSnapshot &s, double x0, double x1, double y0, double y1)
{
    float best = 0;
    for (double x = x0; x <= x1 + 1e-9; x += 0.5 * s.resolution)
        for (double y = y0; y <= y1 + 1e-9; y += 0.5 * s.resolution)
            best = std::max(best, occupancyAt(s, x, y));
    return best;
}

} // namespace

TEST(FocusedMapper, AnEchoBehindAConfidentWallIsNotPlaced)
{
    // A brick wall at 3 m, mapped first; then every profile also shows an echo at 5 m, behind
    // it, as strong as the wall (a multi-path ghost, or a corner seen through the beam's
    // flank). The line of sight to it crosses a cell above focusShadowP (0.65), so it is not
    // placed; with the rule off it becomes a wall of its own.
    const GroundTruth truth = {wall(3.0, -4.0, 3.0, 4.0)};
    const std::vector<SensorPose> drive = straightDrive(0, -0.5, 0, 0.5, 0.0, 120);
    float ghost[2] = {0, 0}, front[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
        IdealProfiler prof(truth, {});
        MappingParams params;
        if (k == 1)
            params.focusShadowP = 1.0;
        auto mapper = makeMapper(Algorithm::Focused, params);
        std::string error;
        for (std::size_t i = 0; i < drive.size(); ++i)
            ASSERT_TRUE(mapper->integrate(i < 40 ? prof.measure(drive[i]) : withGhost(prof, drive[i], 5.0), error)) << error;
        const MapSnapshot s = mapper->snapshot();
        front[k] = occupancyAt(s, 3.0, 0.0);
        ghost[k] = maxOccupancy(s, 4.7, 5.2, -0.6, 0.6);
    }
    EXPECT_GT(front[0], 0.65);
    EXPECT_LT(ghost[0], 0.65);
    EXPECT_GT(front[1], 0.65);
    EXPECT_GT(ghost[1], 0.65); // the rule, not something else, keeps it out
}

TEST(FocusedMapper, MissesBehindTheLastEchoClearAFalseEchoButFreeNothing)
{
    // A ghost at 5 m behind a wall at 3 m is placed (shadow rule off) while the wall is new;
    // then the ghost goes away. Behind the last echo (the wall) a miss still counts, as a
    // miss behind one wall, but bounded by the two-way transmission (-8 dB: p >= 0.42): the
    // false echo is cleared, and the space behind the wall stays unknown, never free. Without
    // misses behind the last echo the ghost stays.
    const GroundTruth truth = {wall(3.0, -4.0, 3.0, 4.0)};
    const std::vector<SensorPose> drive = straightDrive(0, -0.5, 0, 0.5, 0.0, 400);
    float ghost[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
        IdealProfiler prof(truth, {});
        MappingParams params;
        params.focusShadowP = 1.0;
        if (k == 1)
            params.focusFreeBeyondScale = 0.0;
        auto mapper = makeMapper(Algorithm::Focused, params);
        std::string error;
        for (std::size_t i = 0; i < drive.size(); ++i) {
            ASSERT_TRUE(mapper->integrate(i < 60 ? withGhost(prof, drive[i], 5.0) : prof.measure(drive[i]), error)) << error;
        }
        const MapSnapshot s = mapper->snapshot();
        ghost[k] = maxOccupancy(s, 4.7, 5.2, -0.6, 0.6);
        if (k == 0) {
            for (double x : {4.0, 5.0, 6.0})
                EXPECT_GT(occupancyAt(s, x, 0.0), 0.196) << x; // not free
        }
    }
    EXPECT_LT(ghost[0], 0.65);
    EXPECT_GT(ghost[1], 0.65);
}

TEST(FocusedMapper, AStepAlongTheBoresightAddsLessToAnEchoThanAStepAcrossIt)
{
    // A wall at x = 4 m. Driving 1.2 m straight at it, 1 cm a frame (half a view's novelty,
    // focusNoveltyM 2 cm), every view sees it on the same bearing: with focusNoveltyAlong 0 the
    // echoes after the first view weigh nothing (the wall holds what the first view alone
    // gave it, not occupied); with 1 (as the misses) it is mapped. Driving 1.2 m across the
    // beam, 1 cm a frame, counts fully either way.
    const GroundTruth truth = {wall(4.0, -4.0, 4.0, 4.0)};
    float along[2] = {0, 0}, across = 0, first = 0;
    for (int k = 0; k < 4; ++k) {
        IdealProfiler prof(truth, {});
        MappingParams params;
        params.focusNoveltyAlong = k == 1 ? 1.0 : 0.0;
        params.focusStartSpanShare = 0; // the first view's strip alone would make the wall occupied
        auto mapper = makeMapper(Algorithm::Focused, params);
        const std::vector<SensorPose> drive = k == 2 ? straightDrive(1.0, -0.6, 1.0, 0.6, 0.0, 121)
                                                     : straightDrive(0, 0, 1.2, 0, 0.0, k == 3 ? 1 : 121);
        mapDrive(*mapper, prof, drive);
        const float p = maxOccupancy(mapper->snapshot(), 3.9, 4.1, -0.1, 0.1);
        (k < 2 ? along[k] : (k == 2 ? across : first)) = p;
    }
    EXPECT_GT(first, 0.5f);
    EXPECT_NEAR(along[0], first, 1e-6);
    EXPECT_LT(along[0], 0.65f);
    EXPECT_GT(along[1], 0.65f);
    EXPECT_GT(across, 0.65f);
}

TEST(FocusedMapper, TheAlongDiscountHoldsOnlyForStepsNearTheBoresightsLine)
{
    // The boresight along +x at the wall x = 4 m; 0.3 m drives of 1 cm a frame (half a view's
    // novelty) at 45 and at 20 deg to it, with focusNoveltyAlong 0 against 1 (the discount off).
    // At 45 deg with focusNoveltyAlongDeg 30 the step is outside the gate and counts fully: the
    // map is the same cell for cell. With the gate at 90 deg (every step) only the step's part
    // across the boresight counts (sin 45 deg), and at 20 deg the 30 deg gate holds (sin 20
    // deg): the wall gathers less.
    const GroundTruth truth = {wall(4.0, -4.0, 4.0, 4.0)};
    const auto wallSum = [&](double driveDeg, double along, double gateDeg) {
        IdealProfiler prof(truth, {});
        MappingParams params;
        params.focusNoveltyAlong = along;
        params.focusNoveltyAlongDeg = gateDeg;
        auto mapper = makeMapper(Algorithm::Focused, params);
        const double a = driveDeg * std::numbers::pi / 180.0;
        mapDrive(*mapper, prof, straightDrive(0, 0, 0.3 * std::cos(a), 0.3 * std::sin(a), 0.0, 31));
        const MapSnapshot s = mapper->snapshot();
        double sum = 0;
        for (double y = -1.5; y <= 1.5; y += 0.05)
            for (double x = 3.8; x <= 4.2; x += 0.05)
                sum += occupancyAt(s, x, y);
        return sum;
    };
    EXPECT_DOUBLE_EQ(wallSum(45, 0.0, 30), wallSum(45, 1.0, 30));
    EXPECT_LT(wallSum(45, 0.0, 90), wallSum(45, 1.0, 90) - 0.5);
    EXPECT_LT(wallSum(20, 0.0, 30), wallSum(20, 1.0, 30) - 0.5);
}

TEST(FocusedMapper, FarEchoesWeighLessByOneOverRange)
{
    // The same wall at 4 m with focusRangeRefM = 2 m: every placed echo's weight factor is
    // 2 / r (r = 4 m: 0.5) of what it is with the range weight off (same profiles, same fits).
    const std::vector<SensorPose> drive = straightDrive(0, -0.5, 0, 0.5, 0.0, 30);
    const GroundTruth truth = {wall(4.0, -4.0, 4.0, 4.0)};
    std::vector<double> level[2], range;
    for (int k = 0; k < 2; ++k) {
        IdealProfiler prof(truth, {});
        MappingParams params;
        params.focusRangeRefM = k == 0 ? 0.0 : 2.0;
        FocusedMapper mapper(params);
        std::string error;
        for (const SensorPose &p : drive) {
            ASSERT_TRUE(mapper.integrate(prof.measure(p), error));
            for (const FocusedMapper::Placed &placed : mapper.lastPlaced()) {
                level[k].push_back(placed.level);
                if (k == 0)
                    range.push_back(placed.rangeM);
            }
        }
    }
    ASSERT_FALSE(level[0].empty());
    ASSERT_EQ(level[0].size(), level[1].size());
    for (std::size_t i = 0; i < level[0].size(); ++i) {
        EXPECT_NEAR(range[i], 4.0, 0.2) << i;
        EXPECT_NEAR(level[1][i], level[0][i] * 2.0 / range[i], 1e-9) << i;
    }
}

namespace {
// A focused map of `firstPass` through `withWall` (the wall mapped before the misses), with the
// rule that bounds free space behind walls the map holds on or off.
std::unique_ptr<Mapper> wallMappedFirst(bool freeMapWalls, IdealProfiler &withWall, const std::vector<SensorPose> &firstPass)
{
    MappingParams params;
    params.focusFreeMapWalls = freeMapWalls;
    auto mapper = makeMapper(Algorithm::Focused, params);
    std::string error;
    for (const SensorPose &p : firstPass)
        EXPECT_TRUE(mapper->integrate(withWall.measure(p), error)) << error;
    return mapper;
}

// What a cell behind one echo is shown at: 1 / (1 + exp(-0.16 logit 0.12)).
double behindOneEcho() { return 1.0 / (1.0 + std::exp(-std::log(0.12 / 0.88) * std::pow(10.0, -0.8))); }
} // namespace

TEST(FocusedMapper, BehindAWallTheMapHoldsNothingBecomesFreeWhenAProfileMissesIt)
{
    // A wall at 3 m, mapped in a first pass; then every other profile misses its echo (a dashed
    // wall's gap, the band edge):
    // those profiles see only a far wall at 10 m and carve free space through 3 m. Behind the
    // wall the map holds (p > 0.65 on the ray), the bound is that behind one echo,
    // 1 / (1 + exp(-0.16 logit 0.12)) = 0.42, so the space behind stays unknown; with the rule
    // off it becomes free (p < 0.196).
    const GroundTruth near = {wall(3.0, -4.0, 3.0, 4.0), wall(10.0, -6.0, 10.0, 6.0, -40.0)};
    const GroundTruth far = {wall(10.0, -6.0, 10.0, 6.0, -40.0)};
    const std::vector<SensorPose> drive = straightDrive(0, -0.5, 0, 0.5, 0.0, 300);
    float behind[2] = {0, 0}, front[2] = {0, 0}, atWall[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
        IdealProfiler withWall(near, {}), without(far, {});
        auto mapper = wallMappedFirst(k == 0, withWall, straightDrive(0, -0.6, 0, 0.6, 0.0, 60));
        std::string error;
        for (std::size_t i = 0; i < drive.size(); ++i)
            ASSERT_TRUE(mapper->integrate(i % 2 == 0 ? withWall.measure(drive[i]) : without.measure(drive[i]), error));
        const MapSnapshot s = mapper->snapshot();
        front[k] = occupancyAt(s, 1.5, 0.0);
        atWall[k] = occupancyAt(s, 3.0, 0.0);
        behind[k] = occupancyAt(s, 5.0, 0.0);
    }
    const double bound = behindOneEcho();
    EXPECT_LT(front[0], 0.196);
    EXPECT_GT(atWall[0], 0.65);
    EXPECT_NEAR(behind[0], bound, 0.01);
    EXPECT_LT(behind[1], 0.196); // the rule, not something else, keeps it unknown
}

TEST(FocusedMapper, AGrazingDriveAlongAWallLeavesWhatIsBehindItUnknown)
{
    // The beam points along a smooth wall 1 m to the side (heading 0, wall at y = 1, no diffuse
    // floor): no profile has any echo, though from 4.3 m on (1 / tan 13 deg) the wall lies in
    // the beam. Such misses clear false echoes, but show as free only within
    // focusMissRangeM (2 m) of the sensor; beyond, a cell is shown at most as free as behind
    // one echo, 1 / (1 + exp(-0.16 logit 0.12)) = 0.42, "unknown" in the PGM. With the limit
    // at 25 m (every miss shows), the cells behind the wall are free (p < 0.196).
    Surface side = wall(-2.0, 1.0, 40.0, 1.0);
    side.reflectivityDb = -200.0;
    side.diffuseDb = -200.0;
    const GroundTruth truth = {side};
    const std::vector<SensorPose> drive = straightDrive(0, 0, 4, 0, 0.0, 200);
    float near[2] = {0, 0}, behind[2][3] = {};
    bool placed = false;
    for (int k = 0; k < 2; ++k) {
        IdealProfiler prof(truth, {});
        MappingParams params;
        if (k == 1)
            params.focusMissRangeM = 25.0;
        FocusedMapper mapper(params);
        std::string error;
        for (const SensorPose &p : drive) {
            ASSERT_TRUE(mapper.integrate(prof.measure(p), error)) << error;
            placed |= !mapper.lastPlaced().empty();
        }
        const MapSnapshot s = mapper.snapshot();
        near[k] = occupancyAt(s, 5.5, 0.0); // 1.5 m ahead of the last pose
        int j = 0;
        for (double x : {10.0, 14.0, 18.0}) {
            bool observed = false;
            behind[k][j++] = occupancyAt(s, x, 1.5, &observed);
            EXPECT_TRUE(observed) << x; // in the beam, so seen: unknown, not unobserved
        }
    }
    EXPECT_FALSE(placed); // the profiles really had no echo
    const double bound = behindOneEcho();
    EXPECT_LT(near[0], 0.196);
    for (int j = 0; j < 3; ++j) {
        EXPECT_NEAR(behind[0][j], bound, 0.01) << j;
        EXPECT_LT(behind[1][j], 0.196) << j; // the limit, not something else, keeps it unknown
    }
}

TEST(FocusedMapper, ShowsNoFreeSpaceBeyondTheNearestWallTheMapHoldsInTheBeam)
{
    // A wall at 3 m covers the left half of the beam (y >= 0.3), mapped in a first pass; then
    // the profiles see only a far wall at 10 m (as the ones that miss a dashed wall through its
    // gaps). The cell (5, -0.8) lies in the beam's right half, not behind the wall on its own
    // ray, but beyond the nearest wall in the beam: the misses still clear it (what a false
    // echo there would need), yet it is shown at most as free as behind one echo (0.42), since
    // the rays of a wall mapped in dashes slip through the gaps. In front of the wall, free;
    // without the walls the map holds (focusFreeMapWalls off), the cell is shown free.
    const GroundTruth near = {wall(3.0, 0.3, 3.0, 4.0), wall(10.0, -6.0, 10.0, 6.0, -40.0)};
    const GroundTruth far = {wall(10.0, -6.0, 10.0, 6.0, -40.0)};
    float beside[2] = {0, 0}, front[2] = {0, 0}, atWall[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
        IdealProfiler withWall(near, {}), without(far, {});
        auto mapper = wallMappedFirst(k == 0, withWall, straightDrive(0, 0.0, 0, 1.2, 0.0, 60));
        std::string error;
        for (const SensorPose &p : straightDrive(0, 0.0, 0, 0.2, 0.0, 100))
            ASSERT_TRUE(mapper->integrate(without.measure(p), error));
        const MapSnapshot s = mapper->snapshot();
        front[k] = occupancyAt(s, 1.5, 0.0);
        atWall[k] = maxOccupancy(s, 2.9, 3.1, 0.6, 1.0);
        beside[k] = occupancyAt(s, 5.0, -0.8);
    }
    const double bound = behindOneEcho();
    EXPECT_LT(front[0], 0.196);
    EXPECT_GT(atWall[0], 0.65);
    EXPECT_NEAR(beside[0], bound, 0.01);
    EXPECT_LT(beside[1], 0.196);
}
