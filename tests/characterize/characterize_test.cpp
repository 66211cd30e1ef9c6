// radar-characterize end to end (issue 12): each procedure with --auto against a real
// lambda-radard on its shipped scene recovers the scene's truth (beam width within 1 deg,
// material values within 0.5 dB, visibility angle within 3 deg, refined range std within 2 cm),
// and `analyse` on the run's recording writes the same report byte for byte. Runtime failures
// exit 1 with one sentence and keep what was measured in the recording. Steps are coarse so the
// suite stays quick; the defaults are timed by hand (docs/cli.md).
#include "programrunner.h"

#include "rangecalibration.h"
#include "recordingreader.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>
#include <tuple>
#include <unistd.h>

namespace fs = std::filesystem;
using radar::test::ProgramResult;
using radar::test::runProgram;
using radar::test::ServerProcess;

namespace {

class Characterize : public ::testing::Test {
protected:
    void SetUp() override
    {
        const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
        m_dir = fs::temp_directory_path() / (std::string("characterize-") + info->name() + "-" + std::to_string(::getpid()));
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }

    std::string path(const std::string &name) const { return (m_dir / name).string(); }

    bool startServer(const std::string &scene, const std::vector<std::string> &more = {})
    {
        std::vector<std::string> args = {"--backend", "sim", "--scene", radar::test::scenePath(scene)};
        args.insert(args.end(), more.begin(), more.end());
        return m_server.start(args);
    }

    // Runs the procedure into report.json / report.radrec and returns the parsed report.
    ProgramResult run(const std::string &procedure, std::vector<std::string> args, const std::string &input = {})
    {
        std::vector<std::string> all = {procedure, "--connect", m_server.address(), "--out", path("report.json"),
                                        "--csv", path("report.csv"), "--quiet"};
        all.insert(all.end(), args.begin(), args.end());
        return runProgram("radar-characterize", all, input);
    }

    nlohmann::json report() const { return nlohmann::json::parse(radar::test::readFile(path("report.json"))); }

    // analyse on the run's recording writes the same report, byte for byte.
    void expectAnalyseReproduces()
    {
        auto again = runProgram("radar-characterize", {"analyse", "--recording", path("report.radrec"), "--out",
                                                       path("again.json"), "--csv", path("again.csv")});
        ASSERT_EQ(again.status, 0) << again.err;
        EXPECT_EQ(radar::test::readFile(path("again.json")), radar::test::readFile(path("report.json")));
        EXPECT_EQ(radar::test::readFile(path("again.csv")), radar::test::readFile(path("report.csv")));
    }

    void expectCommonKeys(const nlohmann::json &r, const std::string &procedure) const
    {
        EXPECT_EQ(r["procedure"], procedure);
        EXPECT_NE(r["server"].get<std::string>().find("Lambda-SIM"), std::string::npos);
        EXPECT_TRUE(r["config"].is_object());
        EXPECT_TRUE(r["config"].contains("config_id"));
        EXPECT_EQ(r["recording"], fs::weakly_canonical(path("report.radrec")).string());
    }

    // --save-calibration wrote the report's fit as a RangeCalibration that loads back, applies
    // the fit's inverse, and `analyse --save-calibration` on the recording writes the same fit.
    void expectCalibrationSaved(const nlohmann::json &r)
    {
        radar::RangeCalibration c;
        std::string error;
        ASSERT_TRUE(radar::loadRangeCalibration(path("cal.json"), c, error)) << error;
        EXPECT_DOUBLE_EQ(c.scale, r["fit"]["scale"].get<double>());
        EXPECT_DOUBLE_EQ(c.offsetM, r["fit"]["offset_m"].get<double>());
        EXPECT_DOUBLE_EQ(c.scaleStd, r["fit"]["scale_std"].get<double>());
        EXPECT_DOUBLE_EQ(c.offsetStdM, r["fit"]["offset_std_m"].get<double>());
        EXPECT_EQ(c.points, r["fit"]["n"].get<int>());
        EXPECT_EQ(c.server, r["server"].get<std::string>());
        EXPECT_EQ(c.config, r["config"]);
        EXPECT_EQ(c.date.size(), 20u) << c.date; // 2026-12-15T10:02:11Z
        // Least squares leaves no mean residual: the calibrated estimates are unbiased.
        double sum = 0;
        int n = 0;
        for (const auto &step : r["steps"]) {
            if (step["true_m"].get<double>() <= r["min_valid_m"].get<double>())
                continue;
            for (const auto &m : step["refined_m"]) {
                sum += c.apply(m.get<double>()) - step["true_m"].get<double>();
                ++n;
            }
        }
        ASSERT_GT(n, 0);
        EXPECT_NEAR(sum / n, 0.0, 1e-9);
        auto again = runProgram("radar-characterize", {"analyse", "--recording", path("report.radrec"), "--out",
                                                       path("again2.json"), "--save-calibration", path("cal2.json")});
        ASSERT_EQ(again.status, 0) << again.err;
        radar::RangeCalibration c2;
        ASSERT_TRUE(radar::loadRangeCalibration(path("cal2.json"), c2, error)) << error;
        EXPECT_EQ(c2.scale, c.scale);
        EXPECT_EQ(c2.offsetM, c.offsetM);
    }

    fs::path m_dir;
    ServerProcess m_server;
};

} // namespace

TEST_F(Characterize, BeamCrossSectionsRecoverTheSceneBeam)
{
    ASSERT_TRUE(startServer("beam-roof.json"));
    // Horizontal: the scene's azimuth half-power width is 26 deg, no sidelobes.
    auto h = run("beam", {"--auto", "--pan", "-30:30:1", "--tilt", "0", "--per-node", "3"});
    ASSERT_EQ(h.status, 0) << h.err;
    auto r = report();
    expectCommonKeys(r, "beam");
    EXPECT_EQ(r["nodes"].size(), 61u);
    ASSERT_TRUE(r["horizontal"].is_object());
    EXPECT_TRUE(r["vertical"].is_null());
    EXPECT_NEAR(r["horizontal"]["width_deg"].get<double>(), 26.0, 1.0);
    EXPECT_NEAR(r["horizontal"]["peak_deg"].get<double>(), 0.0, 1.0);
    expectAnalyseReproduces();

    // Vertical: the lambda pattern, main lobe 9 deg wide, sidelobes at -1 dB (14.5 deg) and
    // -4.5 dB (25.5 deg) on both sides.
    fs::remove(path("report.radrec"));
    auto v = run("beam", {"--auto", "--pan", "0", "--tilt", "-32:32:1", "--per-node", "3"});
    ASSERT_EQ(v.status, 0) << v.err;
    r = report();
    ASSERT_TRUE(r["vertical"].is_object());
    EXPECT_TRUE(r["horizontal"].is_null());
    EXPECT_NEAR(r["vertical"]["width_deg"].get<double>(), 9.0, 1.0);
    int first = 0, second = 0;
    for (const auto &s : r["vertical"]["sidelobes"]) {
        const double a = std::abs(s["angle_deg"].get<double>()), l = s["level_db"].get<double>();
        first += std::abs(a - 14.5) <= 1.5 && std::abs(l + 1.0) <= 1.0;
        second += std::abs(a - 25.5) <= 1.5 && std::abs(l + 4.5) <= 1.0;
    }
    EXPECT_EQ(first, 2) << r["vertical"].dump();
    EXPECT_EQ(second, 2) << r["vertical"].dump();
    expectAnalyseReproduces();
}

TEST_F(Characterize, BeamMeshReportsEveryNode)
{
    ASSERT_TRUE(startServer("beam-roof.json"));
    auto m = run("beam", {"--auto", "--pan", "-20:20:10", "--tilt", "-20:20:10", "--per-node", "2", "--pdf", path("report.pdf")});
#ifdef RADAR_CHARACTERIZE_PDF
    ASSERT_EQ(m.status, 0) << m.err;
    const std::string pdf = radar::test::readFile(path("report.pdf"));
    EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
    EXPECT_GT(pdf.size(), 2000u);
    EXPECT_FALSE(fs::exists(path("report.pdf.tmp-" + std::to_string(::getpid()))));
#else
    // Built without Qt Gui: --pdf is refused before anything moves.
    ASSERT_EQ(m.status, 2) << m.err;
    EXPECT_NE(m.err.find("--pdf"), std::string::npos) << m.err;
    m = run("beam", {"--auto", "--pan", "-20:20:10", "--tilt", "-20:20:10", "--per-node", "2"});
    ASSERT_EQ(m.status, 0) << m.err;
#endif
    auto r = report();
    ASSERT_EQ(r["nodes"].size(), 25u);
    double strongest = -1e9;
    for (const auto &n : r["nodes"])
        strongest = std::max(strongest, n["level_db"].get<double>());
    EXPECT_DOUBLE_EQ(strongest, 0.0); // levels relative to the strongest node
    EXPECT_TRUE(r["horizontal"].is_object());
    EXPECT_TRUE(r["vertical"].is_object());
    expectAnalyseReproduces();
}

TEST_F(Characterize, RangeRefinedEstimatesStayWithinTwoCentimetres)
{
    ASSERT_TRUE(startServer("range-rail.json")); // reflector 6 m ahead of the sensor's start
    auto g = run("range", {"--auto", "--target-distance", "6", "--from", "1", "--to", "5.5", "--step", "0.25",
                           "--per-step", "3", "--save-calibration", path("cal.json")});
    ASSERT_EQ(g.status, 0) << g.err;
    auto r = report();
    expectCommonKeys(r, "range");
    ASSERT_EQ(r["steps"].size(), 19u);
    EXPECT_EQ(r["steps"][0]["refined_m"].size(), 3u);
    EXPECT_LT(r["refined_error"]["std_m"].get<double>(), 0.02) << r["refined_error"].dump();
    EXPECT_LT(std::abs(r["refined_error"]["mean_m"].get<double>()), 0.05) << r["refined_error"].dump();
    EXPECT_NEAR(r["fit"]["scale"].get<double>(), 1.0, 0.02);
    expectAnalyseReproduces();
    expectCalibrationSaved(r);
}

TEST_F(Characterize, MaterialsRecoverTheTableWithinHalfADecibel)
{
    ASSERT_TRUE(startServer("materials-bench.json"));
    auto g = run("materials", {"--auto", "--samples", "glass,spruce,brick,paper", "--per-sample", "5"});
    ASSERT_EQ(g.status, 0) << g.err;
    auto r = report();
    expectCommonKeys(r, "materials");
    const std::map<std::string, std::pair<double, double>> table = {
        {"glass", {-2.688, -2.768}}, {"spruce", {-3.893, -5.073}}, {"brick", {-8.347, -0.558}}, {"paper", {-0.139, -5.742}}};
    ASSERT_EQ(r["samples"].size(), table.size());
    for (const auto &s : r["samples"]) {
        const auto &want = table.at(s["name"].get<std::string>());
        EXPECT_NEAR(s["transmittance_db"].get<double>(), want.first, 0.5) << s.dump();
        EXPECT_NEAR(s["reflectivity_db"].get<double>(), want.second, 0.5) << s.dump();
    }
    expectAnalyseReproduces();
}

TEST_F(Characterize, VisibilityRecoversTheSurfacesAngle)
{
    // scene.md: glass 18 deg (a smooth pane), brick 26 deg (a rough wall, whose speckle the
    // analysis' lobe fit sees through).
    for (const auto &[scene, material, truth] : {std::tuple{"visibility-pane.json", "glass", 18.0},
                                                 std::tuple{"visibility-wall.json", "brick", 26.0}}) {
        ASSERT_TRUE(startServer(scene));
        fs::remove(path("report.radrec"));
        auto g = run("visibility", {"--auto", "--material", material, "--angles", "-40:40:2", "--per-angle", "3"});
        ASSERT_EQ(g.status, 0) << g.err;
        auto r = report();
        expectCommonKeys(r, "visibility");
        EXPECT_EQ(r["angles"].size(), 41u);
        EXPECT_NEAR(r["visibility_deg"].get<double>(), truth, 3.0) << scene;
        expectAnalyseReproduces();
        m_server.kill();
    }
}

TEST_F(Characterize, AutoNeedsTheSimulatorAndKnownSamples)
{
    ASSERT_TRUE(m_server.start({"--backend", "fake"}));
    auto g = run("beam", {"--auto", "--pan", "0", "--tilt", "0"});
    EXPECT_EQ(g.status, 2) << g.err;
    EXPECT_NE(g.err.find("--auto"), std::string::npos) << g.err;
    EXPECT_EQ(g.errLines(), 1) << g.err;
    m_server.kill();
    ASSERT_TRUE(startServer("materials-bench.json"));
    auto s = run("materials", {"--auto", "--samples", "glass,unobtainium"});
    EXPECT_EQ(s.status, 2) << s.err;
    EXPECT_NE(s.err.find("'unobtainium'"), std::string::npos) << s.err;
    EXPECT_EQ(s.errLines(), 1) << s.err;
}

TEST_F(Characterize, HandStepsWaitForEnterAndEndOfInputStopsTheRun)
{
    ASSERT_TRUE(startServer("materials-bench.json"));
    // Without --auto every sample is placed by hand: two Enters do air and glass, then stdin ends.
    auto g = run("materials", {"--samples", "glass,brick", "--per-sample", "2"}, "\n\n");
    EXPECT_EQ(g.status, 1) << g.err;
    EXPECT_NE(g.err.find("standard input ended"), std::string::npos) << g.err;
    EXPECT_NE(g.err.find("brick"), std::string::npos) << g.err;
    EXPECT_NE(g.err.find(">>> "), std::string::npos) << g.err; // the instructions were shown
    EXPECT_FALSE(fs::exists(path("report.json")));
    // The recording keeps the steps measured before, and analyse reports them.
    radar::recording::RecordingReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(path("report.radrec"), error)) << error;
    EXPECT_GE(reader.frameCount(), 4u);
    auto again = runProgram("radar-characterize", {"analyse", "--recording", path("report.radrec"), "--out", path("partial.json")});
    ASSERT_EQ(again.status, 0) << again.err;
    auto partial = nlohmann::json::parse(radar::test::readFile(path("partial.json")));
    EXPECT_EQ(partial["procedure"], "materials");
}

TEST_F(Characterize, ATargetThatCannotBeFoundIsARuntimeFailure)
{
    const std::string empty = path("empty.json");
    std::ofstream(empty) << R"({"format":"radar-scene/1","name":"empty","seed":3})";
    ASSERT_TRUE(m_server.start({"--backend", "sim", "--scene", empty}));
    auto g = run("beam", {"--auto", "--pan", "-10:10:5", "--tilt", "0", "--per-node", "2"});
    EXPECT_EQ(g.status, 1) << g.err;
    EXPECT_EQ(g.errLines(), 1) << g.err;
    EXPECT_TRUE(fs::exists(path("report.radrec")));
}

TEST_F(Characterize, ALostConnectionStopsTheRunKeepingTheRecording)
{
    ASSERT_TRUE(startServer("beam-roof.json"));
    radar::test::BackgroundProgram p;
    ASSERT_TRUE(p.start("radar-characterize", {"beam", "--connect", m_server.address(), "--out", path("report.json"),
                                               "--auto", "--pan", "-40:40:1", "--tilt", "-40:40:1", "--quiet"}));
    // Wait until a few nodes are in the recording, then take the server away.
    for (int i = 0; i < 200; ++i) {
        radar::recording::RecordingReader reader;
        std::string error;
        if (reader.open(path("report.radrec"), error) && reader.frameCount() >= 30)
            break;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    m_server.kill();
    auto r = p.finish(60);
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(r.errLines(), 1) << r.err;
    EXPECT_NE(r.err.find("report.radrec keeps"), std::string::npos) << r.err;
    radar::recording::RecordingReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(path("report.radrec"), error)) << error;
    EXPECT_GE(reader.frameCount(), 30u);
}

TEST_F(Characterize, ASignalStopsTheRunKeepingWhatWasMeasured)
{
    ASSERT_TRUE(startServer("beam-roof.json"));
    radar::test::BackgroundProgram p;
    ASSERT_TRUE(p.start("radar-characterize", {"beam", "--connect", m_server.address(), "--out", path("report.json"),
                                               "--auto", "--tilt", "0", "--per-node", "20", "--quiet"}));
    for (int i = 0; i < 200; ++i) {
        radar::recording::RecordingReader reader;
        std::string error;
        if (reader.open(path("report.radrec"), error) && reader.frameCount() >= 60)
            break;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    p.signal(SIGINT);
    auto r = p.finish(60);
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(r.errLines(), 1) << r.err;
    EXPECT_NE(r.err.find("interrupted"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("report.json")));
    auto again = runProgram("radar-characterize", {"analyse", "--recording", path("report.radrec"), "--out", path("partial.json")});
    ASSERT_EQ(again.status, 0) << again.err;
    auto partial = nlohmann::json::parse(radar::test::readFile(path("partial.json")));
    EXPECT_GE(partial["nodes"].size(), 2u);
    EXPECT_LT(partial["nodes"].size(), 81u);
}
