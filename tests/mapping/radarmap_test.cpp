// radar-map end to end (cli.md): a simulated scene drive and a recording of the same drive to
// YAML + PGM + PNG, and the exit codes of bad usage and runtime failures.

#include "configjson.h"
#include "ifprocessor.h"
#include "recorder.h"
#include "simulator.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <regex>
#include <sstream>
#include <sys/wait.h>

namespace {

struct Result {
    int status = -1;
    std::string out;
};

Result run(const std::string &args)
{
    const std::string cmd = std::string(RADAR_BINARY_DIR) + "/bin/radar-map " + args + " 2>/dev/null";
    Result r;
    FILE *p = popen(cmd.c_str(), "r");
    if (!p)
        return r;
    std::array<char, 4096> buf{};
    while (fgets(buf.data(), buf.size(), p))
        r.out += buf.data();
    const int st = pclose(p);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return r;
}

std::string slurp(const std::string &path)
{
    std::ifstream f(path, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

} // namespace

TEST(RadarMap, SceneDriveWritesTheRosPairAndPng)
{
    const std::string prefix = std::string(RADAR_BINARY_DIR) + "/radar-map-test";
    const Result r = run("--scene " + std::string(RADAR_SOURCE_DIR) + "/resources/scenes/entrance-hall.json --out " + prefix
                         + " --resolution 0.1 --rate 5 --algorithm logodds");
    ASSERT_EQ(r.status, 0) << r.out;
    std::smatch m;
    const std::regex last(R"(measurements=(\d+) cells=(\d+)\*(\d+) seconds=[0-9.]+\n$)");
    ASSERT_TRUE(std::regex_search(r.out, m, last)) << r.out;
    EXPECT_EQ(std::stoi(m[1]), 58 * 5 + 1); // 58 s drive at 5 Hz, both ends
    const std::string header = "P5\n" + m[2].str() + " " + m[3].str() + "\n255\n";
    const std::string pgm = slurp(prefix + ".pgm");
    ASSERT_EQ(pgm.substr(0, header.size()), header);
    EXPECT_EQ(pgm.size(), header.size() + std::stoul(m[2]) * std::stoul(m[3]));
    for (std::size_t i = header.size(); i < pgm.size(); ++i) {
        const auto v = static_cast<unsigned char>(pgm[i]);
        ASSERT_TRUE(v == 0 || v == 254 || v == 205) << int(v);
    }
    const std::string yaml = slurp(prefix + ".yaml");
    EXPECT_NE(yaml.find("image: radar-map-test.pgm"), std::string::npos);
    EXPECT_NE(yaml.find("resolution: 0.100000"), std::string::npos);
    EXPECT_EQ(slurp(prefix + ".png").substr(1, 3), "PNG");
}

TEST(RadarMap, EvaluateImageDrawsTheErrorsOfASceneDriveAndNeedsAScene)
{
    const std::string prefix = std::string(RADAR_BINARY_DIR) + "/radar-map-errors";
    std::filesystem::remove(prefix + "-errors.png");
    const Result r = run("--scene " + std::string(RADAR_SOURCE_DIR) + "/resources/scenes/entrance-hall.json --out " + prefix
                         + " --resolution 0.1 --rate 5 --evaluate-image " + prefix + "-errors.png");
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("precision="), std::string::npos) << "the image implies --evaluate";
    EXPECT_EQ(slurp(prefix + "-errors.png").substr(1, 3), "PNG");
    EXPECT_EQ(run("--recording a.sqlite --out c --evaluate-image d.png").status, 2);
    EXPECT_EQ(run("--scene a.json --out c --evaluate-image").status, 2);
    EXPECT_EQ(run("--scene " + std::string(RADAR_SOURCE_DIR) + "/resources/scenes/entrance-hall.json --out " + prefix
                  + " --resolution 0.1 --rate 5 --evaluate-image /nonexistent/dir/e.png").status, 1);
}

namespace {

struct Quality {
    double precision = -1, recall = -1;
};

Quality evaluateHallDrive(const std::string &algorithm)
{
    const std::string prefix = std::string(RADAR_BINARY_DIR) + "/radar-map-quality-" + algorithm;
    const Result r = run("--scene " + std::string(RADAR_SOURCE_DIR) + "/resources/scenes/entrance-hall.json --out " + prefix
                         + " --algorithm " + algorithm + " --evaluate");
    Quality q;
    std::smatch m;
    const std::regex line(R"(precision=([0-9.]+) recall=([0-9.]+))");
    if (r.status == 0 && std::regex_search(r.out, m, line))
        q = {std::stod(m[1]), std::stod(m[2])};
    return q;
}

} // namespace

TEST(RadarMap, SimulatedHallDriveThesisAlgorithmRecallsMoreWithoutWorsePrecision)
{
    // The whole chain: the simulator at the module's frame rate, core's processing, both
    // mapping algorithms, the evaluation against the scene's walls. The thesis algorithm keeps
    // the walls the baseline loses (recall), at no worse precision. Precision above 0.35 also
    // guards the simulator's rough walls: with a wall's diffuse part as one point echo, oblique
    // walls were crisp targets drawn as arcs, and precision was 0.30 (docs/mapping.md).
    const Quality thesis = evaluateHallDrive("radar");
    const Quality baseline = evaluateHallDrive("logodds");
    ASSERT_GE(thesis.precision, 0.0);
    ASSERT_GE(baseline.precision, 0.0);
    EXPECT_GT(thesis.recall, 0.9);
    EXPECT_GT(thesis.recall, baseline.recall + 0.15);
    EXPECT_GE(thesis.precision, baseline.precision);
    EXPECT_GT(thesis.precision, 0.35);
}

namespace {

struct Scores {
    double precision = -1, recall = -1;
    double f1() const { return precision + recall > 0 ? 2 * precision * recall / (precision + recall) : 0; }
};

// rateHz 0: the module's own frame rate (the default configuration's frame period, about
// 250 frames/s), as radar-map runs without --rate.
Scores evaluateDrive(const std::string &scene, const std::string &algorithm, int rateHz = 50)
{
    // 50 frames/s instead of the module's keeps most checks short; docs/mapping.md has both.
    const std::string prefix = std::string(RADAR_BINARY_DIR) + "/radar-map-e2e-" + scene + "-" + algorithm + "-" + std::to_string(rateHz);
    const Result r = run("--scene " + std::string(RADAR_SOURCE_DIR) + "/resources/scenes/" + scene + ".json --out " + prefix
                         + " --algorithm " + algorithm + (rateHz > 0 ? " --rate " + std::to_string(rateHz) : std::string())
                         + " --evaluate");
    Scores q;
    std::smatch m;
    const std::regex line(R"(precision=([0-9.]+) recall=([0-9.]+))");
    if (r.status == 0 && std::regex_search(r.out, m, line))
        q = {std::stod(m[1]), std::stod(m[2])};
    return q;
}

} // namespace

TEST(RadarMap, FocusedBeatsTheThesisOnEveryShippedDrive)
{
    // Simulator, processing and mapping end to end, one parameter set: on every drive it was
    // tuned on the focused algorithm (the default) keeps most of the walls and draws far fewer false
    // cells than the thesis'. Measured at 50 frames/s, focused / thesis: precision 0.831 /
    // 0.426, 0.766 / 0.085, 0.851 / 0.409, 0.877 / 0.278; recall 0.941 / 0.987, 0.932 / 0.777,
    // 0.989 / 1.000, 0.976 / 1.000 (entrance-hall, corridor-drive, pillar-room, l-hall); F1
    // 0.29 to 0.69 above the thesis'.
    for (const char *scene : {"entrance-hall", "corridor-drive", "pillar-room", "l-hall"}) {
        const Scores focused = evaluateDrive(scene, "focused"), thesis = evaluateDrive(scene, "radar");
        ASSERT_GE(focused.precision, 0.0) << scene;
        ASSERT_GE(thesis.precision, 0.0) << scene;
        EXPECT_GT(focused.f1(), thesis.f1() + 0.25) << scene;
        EXPECT_GT(focused.f1(), 0.78) << scene;
        EXPECT_GT(focused.precision, thesis.precision + 0.38) << scene;
        EXPECT_GT(focused.precision, 0.7) << scene;
        EXPECT_GT(focused.recall, 0.88) << scene;
        EXPECT_GT(focused.recall, thesis.recall - 0.1) << scene;
    }
}

TEST(RadarMap, FocusedMeetsTheGoalsAtTheModulesFrameRate)
{
    // The goals of docs/mapping.md at the module's frame rate, as a user's radar-map runs:
    // F1 >= 0.8 with precision >= 0.7, F1 at least 0.2 above the thesis', recall at most 0.05
    // below it. Measured: 0.847 / 0.941, 0.792 / 0.966, 0.864 / 0.983, 0.907 / 0.984 against
    // the thesis' 0.361 / 0.987, 0.085 / 0.807, 0.368 / 1.000, 0.217 / 1.000. entrance-hall
    // meets the recall goal by two samples (594 of 631, 592 needed; the printed recall is
    // rounded to 0.001, so the margin here is 0.0005).
    for (const char *scene : {"entrance-hall", "corridor-drive", "pillar-room", "l-hall"}) {
        const Scores focused = evaluateDrive(scene, "focused", 0), thesis = evaluateDrive(scene, "radar", 0);
        ASSERT_GE(focused.precision, 0.0) << scene;
        ASSERT_GE(thesis.precision, 0.0) << scene;
        EXPECT_GE(focused.f1(), 0.8) << scene;
        EXPECT_GE(focused.precision, 0.7) << scene;
        EXPECT_GE(focused.f1(), thesis.f1() + 0.2) << scene;
        EXPECT_GE(focused.recall, thesis.recall - 0.05 - 0.0005) << scene;
    }
}

namespace {

// The recall goal against the thesis' 1.000 (0.95) and a precision kept well above 0.7, for a
// drive simulated at other frame rates than the module's.
void expectRecallAtRates(const char *scene, std::initializer_list<int> rates)
{
    for (int hz : rates) {
        const Scores focused = evaluateDrive(scene, "focused", hz);
        ASSERT_GE(focused.precision, 0.0) << scene << " " << hz;
        EXPECT_GE(focused.recall, 0.95) << scene << " " << hz;
        EXPECT_GE(focused.precision, 0.8) << scene << " " << hz;
    }
}

} // namespace

TEST(RadarMap, FocusedRecallsTheFarWallsOfTheLHallAtOtherFrameRates)
{
    // l-hall's end wall (18 m away) and the walls seen through the x = 16 m wall are seen
    // straight on for a few views, then for seconds at 10-25 deg incidence, where so far a
    // wall no longer answers. With one lobe width at every range those misses wore them away
    // at most frame rates (recall 0.932, 0.882 and 0.923 at 150, 175 and 250 frames/s; the
    // thesis' is 1.000 at each); with the lobe narrowing beyond focusRangeRefM
    // (focusNormalFalloff) 0.965, 0.978 and 0.976; with another face's prior 0.989, 0.980
    // and 0.975.
    expectRecallAtRates("l-hall", {150, 175, 250});
}

TEST(RadarMap, FocusedRecallsThePillarRoomsWestWallAtOtherFrameRates)
{
    // pillar-room's ytong west wall at y = 3.9-4.9 m: the drive's first metres see it at 44-53
    // deg, where a weak echo now and then gives its cells a normal and the misses between them
    // carve it to the free bound; then the turn 10.5 m away sees it straight on, 30 deg from
    // that normal. Without another face's prior (echoprior.h) recall was 0.889, 0.910 and
    // 0.872 at 150, 175 and 225 frames/s against the thesis' 1.000 (the goal: 0.95); with it
    // 0.981, 1.000 and 0.974.
    expectRecallAtRates("pillar-room", {150, 175, 225});
}

TEST(RadarMap, FocusedBeatsTheThesisOnTheCheckDrive)
{
    // storage-hall was made after the parameters were set, and nothing was tuned on it
    // (docs/mapping.md, "Limits"). At the module's frame rate focused / thesis: precision
    // 0.883 / 0.294, recall 0.815 / 0.987, F1 0.847 / 0.450. F1 and precision beat the thesis'
    // by far; recall is short of the goal (0.937): the far wall seen only from the turn, 16 m
    // away, and the crate's back face seen through it. The recall floor is today's less 0.02:
    // a change that loses more shows here.
    const Scores focused = evaluateDrive("storage-hall", "focused", 0), thesis = evaluateDrive("storage-hall", "radar", 0);
    ASSERT_GE(focused.precision, 0.0);
    ASSERT_GE(thesis.precision, 0.0);
    EXPECT_GT(focused.f1(), thesis.f1() + 0.3);
    EXPECT_GT(focused.precision, thesis.precision + 0.5);
    EXPECT_GE(focused.recall, 0.795);
}

TEST(RadarMap, ExitCodes)
{
    EXPECT_EQ(run("--help").status, 0);
    EXPECT_EQ(run("--version").status, 0);
    EXPECT_EQ(run("").status, 2);
    EXPECT_EQ(run("--scene a.json").status, 2);                      // no --out
    EXPECT_EQ(run("--scene a.json --recording b --out c").status, 2); // both inputs
    EXPECT_EQ(run("--scene a.json --out c --resolution -1").status, 2);
    EXPECT_EQ(run("--scene a.json --out c --algorithm octomap").status, 2);
    EXPECT_EQ(run("--frobnicate").status, 2);
    EXPECT_EQ(run("--scene /nonexistent/scene.json --out /tmp/x").status, 1);
    EXPECT_EQ(run("--recording /nonexistent/rec.sqlite --out /tmp/x").status, 1);
    EXPECT_EQ(run("--scene " + std::string(RADAR_SOURCE_DIR) + "/resources/scenes/entrance-hall.json --out /nonexistent/dir/x").status, 1);
    EXPECT_EQ(run("--scene " + std::string(RADAR_SOURCE_DIR) + "/resources/scenes/lab-reflector.json --out /tmp/x").status, 1);
}

namespace {

// Records the scene's drive at `hz` as IF frames with poses, the way radar-record would, plus
// `poseless` frames without a pose.
void recordDrive(const std::string &scenePath, const std::string &path, double hz, int poseless,
                 radar::FrameKind kind = radar::FrameKind::If)
{
    using namespace radar;
    sim::Scene scene;
    std::string error;
    ASSERT_TRUE(sim::loadSceneFile(scenePath, scene, error)) << error;
    sim::Simulator simulator(scene);
    const RadarConfig config;
    const DerivedParams derived = derive(config);
    RadarConfig perRamp = config;
    perRamp.processing.ramps = RampProcessing::PerRamp;
    IfProcessor processor(perRamp);
    std::filesystem::remove(path);
    recording::Recorder rec;
    ASSERT_TRUE(rec.create(path, recording::SessionInfo{})) << rec.lastError();
    ASSERT_TRUE(rec.addConfig(1, toJson(config, 1).dump(), toJson(derived).dump())) << rec.lastError();
    sim::SensorState base;
    base.x = scene.sensor.position[0];
    base.y = scene.sensor.position[1];
    base.z = scene.sensor.position[2];
    base.headingDeg = scene.sensor.headingDeg;
    const int frames = static_cast<int>(std::floor(simulator.trajectoryDuration() * hz + 1e-9)) + 1;
    std::uint64_t seq = 0;
    for (int i = 0; i < frames + poseless; ++i) {
        const double t = i < frames ? i / hz : 0.0;
        const sim::SensorState s = simulator.trajectoryState(t, base);
        Frame f;
        f.seq = ++seq;
        f.tNs = 1'000'000'000ull + seq * 1'000'000ull;
        f.kind = kind;
        f.configId = 1;
        simulator.acquire(config, derived, t, s, f.ifCodes);
        if (kind == FrameKind::Spectrum) {
            f.spectrumDb = processor.process(f.ifCodes).db; // what a SPECTRUM stream carries
            f.ifCodes.clear();
        }
        if (i < frames) {
            f.pose.x = static_cast<float>(s.x);
            f.pose.y = static_cast<float>(s.y);
            f.pose.z = static_cast<float>(s.z);
            f.pose.headingDeg = static_cast<float>(s.headingDeg);
            f.sweeperDeg = static_cast<float>(s.sweeperDeg);
        }
        ASSERT_TRUE(rec.writeFrame(f)) << rec.lastError();
    }
    ASSERT_TRUE(rec.close()) << rec.error();
}

} // namespace

TEST(RadarMap, RecordingOfADriveGivesTheSceneDrivesMap)
{
    const std::string scene = std::string(RADAR_SOURCE_DIR) + "/resources/scenes/entrance-hall.json";
    const std::string dir = std::string(RADAR_BINARY_DIR);
    const std::string path = dir + "/radar-map-test-drive.sqlite";
    recordDrive(scene, path, 5.0, 7);
    const Result fromRec = run("--recording " + path + " --out " + dir + "/radar-map-rec --resolution 0.1");
    ASSERT_EQ(fromRec.status, 0) << fromRec.out;
    EXPECT_NE(fromRec.out.find("measurements=291 "), std::string::npos) << fromRec.out; // the 7 poseless frames skipped
    const Result fromScene = run("--scene " + scene + " --out " + dir + "/radar-map-scene --resolution 0.1 --rate 5");
    ASSERT_EQ(fromScene.status, 0) << fromScene.out;
    // Same frames, poses through float32 in the file: the maps agree but for rounding.
    const std::string a = slurp(dir + "/radar-map-rec.pgm"), b = slurp(dir + "/radar-map-scene.pgm");
    ASSERT_EQ(a.size(), b.size());
    std::size_t differ = 0, occupied = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        differ += a[i] != b[i];
        occupied += a[i] == 0;
    }
    EXPECT_GT(occupied, 100u);
    EXPECT_LT(differ, a.size() / 200) << differ << " of " << a.size();
    std::filesystem::remove(path);
}

TEST(RadarMap, SpectrumRecordingMapsWithTheRecordedBinSize)
{
    const std::string scene = std::string(RADAR_SOURCE_DIR) + "/resources/scenes/entrance-hall.json";
    const std::string dir = std::string(RADAR_BINARY_DIR);
    const std::string path = dir + "/radar-map-test-spectra.sqlite";
    recordDrive(scene, path, 5.0, 0, radar::FrameKind::Spectrum);
    const Result fromRec = run("--recording " + path + " --out " + dir + "/radar-map-spec --resolution 0.1");
    ASSERT_EQ(fromRec.status, 0) << fromRec.out;
    EXPECT_NE(fromRec.out.find("measurements=291 "), std::string::npos) << fromRec.out;
    const Result fromScene = run("--scene " + scene + " --out " + dir + "/radar-map-scene2 --resolution 0.1 --rate 5");
    ASSERT_EQ(fromScene.status, 0);
    const std::string a = slurp(dir + "/radar-map-spec.pgm"), b = slurp(dir + "/radar-map-scene2.pgm");
    ASSERT_EQ(a.size(), b.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        differ += a[i] != b[i];
    EXPECT_LT(differ, a.size() / 200);
    std::filesystem::remove(path);
}

TEST(RadarMap, RangeCalibrationOptionReadsTheFileAndMovesTheEchoes)
{
    const std::string dir = std::string(RADAR_BINARY_DIR);
    const std::string scene = std::string(RADAR_SOURCE_DIR) + "/resources/scenes/entrance-hall.json";
    auto write = [&](const std::string &name, const std::string &text) {
        std::ofstream(dir + "/" + name) << text;
        return dir + "/" + name;
    };
    auto calibration = [](double scale, double offset) {
        return R"({"format": "radar-range-calibration", "version": 1, "scale": )" + std::to_string(scale) +
               R"(, "scale_std": 0, "offset_m": )" + std::to_string(offset) +
               R"(, "offset_std_m": 0, "points": 10, "date": "2026-12-15T10:00:00Z", "server": "test", "config": {}})";
    };
    const std::string common = " --resolution 0.1 --rate 5 --algorithm logodds";
    // A file that does not read is bad usage, before anything is mapped.
    EXPECT_EQ(run("--scene " + scene + " --out " + dir + "/x --range-calibration " + write("cal-bad.json", "{}")).status, 2);
    EXPECT_EQ(run("--scene " + scene + " --out " + dir + "/x --range-calibration /nonexistent/cal.json").status, 2);
    EXPECT_EQ(run("--scene " + scene + " --out " + dir + "/x --range-calibration " +
                  write("cal-wild.json", calibration(3.0, 0))).status, 2);
    // The identity changes nothing; a real calibration moves the walls.
    ASSERT_EQ(run("--scene " + scene + " --out " + dir + "/radar-map-cal0" + common).status, 0);
    ASSERT_EQ(run("--scene " + scene + " --out " + dir + "/radar-map-cal1" + common + " --range-calibration " +
                  write("cal-identity.json", calibration(1.0, 0.0))).status, 0);
    ASSERT_EQ(run("--scene " + scene + " --out " + dir + "/radar-map-cal2" + common + " --range-calibration " +
                  write("cal-real.json", calibration(1.02, 0.05))).status, 0);
    const std::string plain = slurp(dir + "/radar-map-cal0.pgm");
    EXPECT_EQ(slurp(dir + "/radar-map-cal1.pgm"), plain);
    EXPECT_NE(slurp(dir + "/radar-map-cal2.pgm"), plain);
}
