// Map quality against true geometry: the evaluation itself (occupied cells, and free space
// behind walls), the thesis algorithm against the baseline on grazing-angle scans, and the
// shipped scenes mapped with ideal profiles.

#include "mapquality.h"
#include "synthetic.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <numbers>

using namespace radar::mapping;
using namespace radar::mapping::test;

namespace {
// 4 m x 4 m of unknown cells, 0.1 m each: x from 0 to 4 m, y from -2 to 2 m.
MapSnapshot unknownMap()
{
    return seenMap(0.1, 0, -20, 40, 40, 0.5f);
}

// The wall x = 2, -1 < y < 1 drawn as occupied cells.
void markWallAtX2(MapSnapshot &s)
{
    for (int row = 0; row < s.height; ++row)
        s.occupancy[s.index(20, row)] = s.cellCentreY(row) > -1 && s.cellCentreY(row) < 1 ? 0.9f : 0.5f;
}
} // namespace

TEST(MapQuality, PerfectAndEmptyMaps)
{
    const GroundTruth truth = {wall(2.0, -1.0, 2.0, 1.0)};
    MapSnapshot s = unknownMap();
    const std::vector<SensorPose> drive = {{0.0, 0.0, 1.0, 0.0}};
    MapQuality q = evaluateMap(s, truth, drive);
    EXPECT_EQ(q.occupiedCells, 0);
    EXPECT_DOUBLE_EQ(q.recall, 0.0);
    // Seen from (0, 0) within the beam (+-13 deg): |y| <= 2 tan 13 = 0.462 m of the 2 m wall.
    EXPECT_NEAR(q.seeableSamples * 0.05, 2 * 2.0 * std::tan(13.0 * std::numbers::pi / 180.0), 0.1);
    markWallAtX2(s);
    s.occupancy[s.index(5, 5)] = 0.9f; // one false cell far from the wall
    q = evaluateMap(s, truth, drive);
    EXPECT_DOUBLE_EQ(q.recall, 1.0);
    EXPECT_EQ(q.occupiedCells, 21);
    EXPECT_NEAR(q.precision, 20.0 / 21.0, 1e-12);
}

TEST(MapQuality, AReflectorMappedIsATrueCellNotAFalseOne)
{
    // A wall at x = 2 and a corner reflector at (1, 1.5): a map that shows both is all true. The
    // reflector is not a surface, so recall (of the wall) does not change; before the scene's
    // reflectors reached the evaluation the reflector's cell counted as false.
    const GroundTruth truth = {wall(2.0, -1.0, 2.0, 1.0)};
    MapSnapshot s = unknownMap();
    markWallAtX2(s);
    s.occupancy[s.index(10, 35)] = 0.9f; // the cell at (1.05, 1.55)
    const std::vector<SensorPose> drive = {{0.0, 0.0, 1.0, 0.0}};
    QualityOptions o;
    const MapQuality without = evaluateMap(s, truth, drive, o);
    o.pointTargets = {{1.0, 1.5}};
    const MapQuality with = evaluateMap(s, truth, drive, o);
    EXPECT_NEAR(without.precision, 20.0 / 21.0, 1e-12);
    EXPECT_DOUBLE_EQ(with.precision, 1.0);
    EXPECT_DOUBLE_EQ(with.recall, without.recall);

    std::vector<std::array<double, 2>> points;
    std::string error;
    ASSERT_TRUE(reflectorsFromScene(nlohmann::json::parse(R"({"reflectors": [{"position": [13, 4.5, 0.6], "rcs_dbsm": 10}]})"),
                                    points, error)) << error;
    ASSERT_EQ(points.size(), 1u);
    EXPECT_DOUBLE_EQ(points[0][0], 13.0);
    EXPECT_DOUBLE_EQ(points[0][1], 4.5);
    EXPECT_FALSE(reflectorsFromScene(nlohmann::json::parse(R"({"reflectors": [{"position": "here"}]})"), points, error));
    EXPECT_NE(error.find("reflectors[0].position"), std::string::npos) << error;
    EXPECT_EQ(points.size(), 1u); // unchanged
}

TEST(MapQuality, OpaqueWallsHideWhatIsBehindThem)
{
    const GroundTruth truth = {wall(2.0, -3.0, 2.0, 3.0), wall(4.0, -3.0, 4.0, 3.0)};
    MapSnapshot s;
    s.resolution = 0.1;
    s.width = s.height = 1;
    s.occupancy = {0.5f};
    const MapQuality q = evaluateMap(s, truth, {{0.0, 0.0, 1.0, 0.0}});
    EXPECT_GT(q.surfaceRecall[0], -0.5);
    EXPECT_EQ(q.surfaceRecall[1], -1.0);
}

TEST(MapQuality, ThesisKeepsWallsTheBaselineLosesToGrazingScans)
{
    // Drive 1 looks at the wall straight on; drive 2 comes back looking along it at 60 deg
    // incidence, where the wall gives no echo (6.2.2) and every scan says "free".
    const GroundTruth truth = {wall(-2.0, 3.0, 22.0, 3.0)};
    std::vector<SensorPose> drive = straightDrive(0, 0, 20, 0, 90.0, 100);
    const std::vector<SensorPose> back = straightDrive(20, 0, 0, 0, 150.0, 400);
    drive.insert(drive.end(), back.begin(), back.end());
    for (bool exact : {false, true}) {
        MappingParams params;
        params.exactArc = exact;
        MapQuality q[2];
        for (Algorithm a : {Algorithm::Radar, Algorithm::LogOdds}) {
            IdealProfiler prof(truth, {});
            auto mapper = makeMapper(a, params);
            mapDrive(*mapper, prof, drive);
            q[a == Algorithm::Radar ? 0 : 1] = evaluateMap(mapper->snapshot(), truth, drive);
        }
        EXPECT_GT(q[0].recall, 0.9) << "exact arc " << exact;
        EXPECT_LT(q[1].recall, 0.5) << "exact arc " << exact;
        EXPECT_GE(q[0].precision, q[1].precision - 0.01) << "exact arc " << exact; // not worse (within a point)
    }
}

namespace {

// The scene's drive sampled at `hz`: waypoints interpolated linearly (heading too), the mount
// angle and the sweeper added, as scene.md defines.
std::vector<SensorPose> sceneDrive(const nlohmann::json &scene, double hz)
{
    std::vector<SensorPose> out;
    const auto &t = scene["trajectory"];
    const double mount = t.value("mount_deg", 0.0);
    double amp = 0, period = 1;
    if (t.contains("sweeper")) {
        amp = t["sweeper"].value("amplitude_deg", 0.0);
        period = t["sweeper"].value("period_s", 1.0);
    }
    const auto &w = t["waypoints"];
    const double z = scene.contains("sensor") && scene["sensor"].contains("position") ? scene["sensor"]["position"][2].get<double>() : 1.3;
    const double end = w.back()["t"].get<double>();
    std::size_t k = 0;
    for (double time = w.front()["t"].get<double>(); time <= end; time += 1.0 / hz) {
        while (k + 2 < w.size() && w[k + 1]["t"].get<double>() < time)
            ++k;
        const double t0 = w[k]["t"], t1 = w[k + 1]["t"];
        const double f = t1 > t0 ? std::clamp((time - t0) / (t1 - t0), 0.0, 1.0) : 0.0;
        auto lerp = [&](const char *key) { return w[k][key].get<double>() + f * (w[k + 1][key].get<double>() - w[k][key].get<double>()); };
        const double sweep = amp * std::sin(2 * std::numbers::pi * time / period);
        out.push_back({lerp("x"), lerp("y"), z, lerp("heading_deg") + mount + sweep});
    }
    return out;
}

std::vector<std::string> shippedScenes()
{
    std::vector<std::string> out;
    const std::filesystem::path dir = std::filesystem::path(RADAR_SOURCE_DIR) / "resources" / "scenes";
    if (std::filesystem::is_directory(dir))
        for (const auto &e : std::filesystem::directory_iterator(dir))
            if (e.path().extension() == ".json")
                out.push_back(e.path().string());
    return out;
}

} // namespace

TEST(MapQuality, ShippedScenesThesisAlgorithmRecallsMoreWithoutWorsePrecision)
{
    for (const std::string &path : shippedScenes()) {
        std::ifstream f(path);
        ASSERT_TRUE(f) << path;
        const nlohmann::json scene = nlohmann::json::parse(f);
        if (!scene.contains("trajectory"))
            continue; // nothing to drive
        GroundTruth truth;
        std::string error;
        ASSERT_TRUE(groundTruthFromScene(scene, truth, error)) << path << ": " << error;
        const std::vector<SensorPose> drive = sceneDrive(scene, 25.0);
        MapQuality q[2];
        for (Algorithm a : {Algorithm::Radar, Algorithm::LogOdds}) {
            IdealProfileOptions o;
            o.jitterDb = 2.0;
            IdealProfiler prof(truth, o);
            auto mapper = makeMapper(a, MappingParams{});
            mapDrive(*mapper, prof, drive);
            q[a == Algorithm::Radar ? 0 : 1] = evaluateMap(mapper->snapshot(), truth, drive);
        }
        std::cout << path << ": radar precision " << q[0].precision << " recall " << q[0].recall
                  << "; logodds precision " << q[1].precision << " recall " << q[1].recall << "\n";
        EXPECT_GT(q[0].recall, 0.6) << path;
        EXPECT_GE(q[0].recall, q[1].recall) << path;
        // Both algorithms smear walls along the 26 deg arc; the thesis algorithm keeps more of
        // what it saw, so its precision may sit up to 3 points below the baseline's while its
        // recall is far higher (docs/mapping.md lists the figures).
        EXPECT_GE(q[0].precision, q[1].precision - 0.03) << path;
    }
}

TEST(MapQuality, FreeSpaceBehindAnOpaqueWallIsCounted)
{
    // All 1,600 cells free (p 0.1), a brick wall x = 2, -1 < y < 1, the sensor at the origin:
    // the cells whose line of sight crosses the wall are those beyond x = 2 with |y| <= x / 2,
    // 20 to 40 per column of centres 2.05 ... 3.95 m, 600 in all.
    const GroundTruth brick = {wall(2.0, -1.0, 2.0, 1.0)};
    MapSnapshot s = seenMap(0.1, 0, -20, 40, 40, 0.1f);
    FreeQuality f = evaluateFreeSpace(s, brick, {{0.0, 0.0, 1.0, 0.0}});
    EXPECT_EQ(f.freeCells, 1600);
    EXPECT_EQ(f.freeBehindWalls, 600);
    EXPECT_DOUBLE_EQ(f.behindShare(), 600.0 / 1600.0);
    // A pose beyond the wall sees them; glass (-2.7 dB) is no wall for this; unknown is not free.
    EXPECT_EQ(evaluateFreeSpace(s, brick, {{0.0, 0.0, 1.0, 0.0}, {3.0, 0.0, 1.0, 180.0}}).freeBehindWalls, 0);
    GroundTruth glass = brick;
    glass[0].transmittanceDb = -2.7;
    EXPECT_EQ(evaluateFreeSpace(s, glass, {{0.0, 0.0, 1.0, 0.0}}).freeBehindWalls, 0);
    s = seenMap(0.1, 0, -20, 40, 40, 0.5f);
    EXPECT_EQ(evaluateFreeSpace(s, brick, {{0.0, 0.0, 1.0, 0.0}}).freeCells, 0);
    // Out of range (rangeMaxM) is not seen either: with 1 m only the half disc of pi / 2 m^2
    // (157 cells) around the sensor is, the other 1,443 are not.
    s = seenMap(0.1, 0, -20, 40, 40, 0.1f);
    QualityOptions near;
    near.rangeMaxM = 1.0;
    f = evaluateFreeSpace(s, {}, {{0.0, 0.0, 1.0, 0.0}}, near);
    EXPECT_NEAR(f.freeBehindWalls, 1443, 3);
}
