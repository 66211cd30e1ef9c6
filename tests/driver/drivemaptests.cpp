// A drive through a real lambda-radard maps what the scene maps (issue 13): the server runs the
// scene's trajectory (SIM:DRIVe ON, --fast: simulated time), radar-record records the whole
// drive as IF and as spectrum frames, radar-map's code maps each recording, and each map scores
// within 0.05 F1 of radar-map --scene's map of the same scene against the scene's true walls.
#include "childprocess.h"
#include "groundtruth.h"
#include "jsonparse.h"
#include "mapinputs.h"
#include "mapper.h"
#include "mapquality.h"
#include "scene.h"
#include "syncclient.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

using namespace radar;

namespace {

const std::string kBin = std::string(RADAR_BINARY_DIR) + "/bin/";

struct Scored {
    double precision = 0, recall = 0;
    double f1() const { return precision + recall > 0 ? 2 * precision * recall / (precision + recall) : 0; }
};

std::string scenePath(const std::string &name) { return std::string(RADAR_SOURCE_DIR) + "/resources/scenes/" + name + ".json"; }

// radar-map's parameters for a scene: the defaults with the scene's beam width (app/map/main.cpp).
mapping::MappingParams paramsFor(const std::string &scene)
{
    mapping::MappingParams p;
    sim::Scene s;
    std::string error;
    if (sim::loadSceneFile(scene, s, error))
        p.beamWidthDeg = s.sensor.azimuthHpbwDeg;
    return p;
}

// radar-map --evaluate's score.
Scored score(const std::string &scene, const mapping::MappingParams &params, const mapping::Mapper &mapper)
{
    std::ifstream in(scene);
    std::stringstream text;
    text << in.rdbuf();
    nlohmann::json json;
    std::string error;
    EXPECT_TRUE(parseJson(text.str(), json, error)) << error;
    mapping::GroundTruth truth;
    EXPECT_TRUE(mapping::groundTruthFromScene(json, truth, error)) << error;
    const mapping::MapSnapshot snapshot = mapper.snapshot();
    mapping::QualityOptions q;
    q.rangeMinM = params.rangeMinM;
    q.rangeMaxM = params.rangeMaxM;
    q.beamWidthDeg = params.beamWidthDeg;
    const mapping::MapQuality r = mapping::evaluateMap(snapshot, truth, snapshot.trajectory, q);
    return {r.precision, r.recall};
}

class DriveMap : public ::testing::TestWithParam<std::string> {
protected:
    void SetUp() override
    {
        m_dir = std::filesystem::temp_directory_path() / ("drivemap-" + std::to_string(::getpid()) + "-" + GetParam());
        std::filesystem::create_directories(m_dir);
        std::string error;
        ASSERT_TRUE(m_server.start({kBin + "lambda-radard", "--backend", "sim", "--scene", scenePath(GetParam()), "--fast",
                                    "--listen", "127.0.0.1:0", "--quiet"},
                                   (m_dir / "server.log").string(), error))
            << error;
        std::string line;
        ASSERT_TRUE(m_server.readLine(line, 20000)) << "lambda-radard printed no listening line";
        std::smatch m;
        ASSERT_TRUE(std::regex_search(line, m, std::regex(R"(listening on (127\.0\.0\.1:\d+))"))) << line;
        m_address = m[1];
        ASSERT_TRUE(m_client.connect(m_address, 5000, error)) << error;
    }
    void TearDown() override
    {
        m_client.close();
        m_server.terminate(5000);
        std::error_code ec;
        std::filesystem::remove_all(m_dir, ec);
    }

    std::string query(const std::string &line)
    {
        std::string answer, error;
        EXPECT_TRUE(m_client.query(line, answer, error)) << line << ": " << error;
        return answer;
    }
    void command(const std::string &line)
    {
        std::string error;
        EXPECT_TRUE(m_client.command(line, error)) << line << ": " << error;
    }

    // The whole drive from its start, recorded by radar-record as `kind` frames.
    std::string recordDrive(const std::string &kind, std::uint64_t frames)
    {
        command("INIT:CONT OFF");
        command("SIM:DRIV OFF");
        command("SIM:DRIV ON"); // the trajectory from its first waypoint
        const std::string out = (m_dir / (kind + ".rec")).string();
        soak::ChildProcess recorder;
        std::string error;
        EXPECT_TRUE(recorder.start({kBin + "radar-record", "--connect", m_address, "--out", out, "--frames",
                                    std::to_string(frames), "--kind", kind},
                                   (m_dir / ("record-" + kind + ".log")).string(), error))
            << error;
        EXPECT_EQ(recorder.wait(240000), 0) << "radar-record --kind " << kind << " failed; see its log";
        std::ifstream log(m_dir / ("record-" + kind + ".log"));
        std::string line, last;
        while (std::getline(log, line))
            if (!line.empty())
                last = line;
        std::printf("%s: radar-record --kind %s: %s\n", GetParam().c_str(), kind.c_str(), last.c_str());
        command("INIT:CONT OFF");
        return out;
    }

    Scored mapRecorded(const std::string &recording)
    {
        const mapping::MappingParams params = paramsFor(scenePath(GetParam()));
        auto mapper = mapping::makeMapper(mapping::Algorithm::Radar, params);
        mapapp::InputStats stats;
        std::string error;
        EXPECT_TRUE(mapapp::mapRecording(recording, true, *mapper, stats, error)) << error;
        return score(scenePath(GetParam()), params, *mapper);
    }

    std::filesystem::path m_dir;
    soak::ChildProcess m_server;
    client::SyncClient m_client;
    std::string m_address;
};

} // namespace

TEST_P(DriveMap, RecordedDrivesMapWithinPointZeroFiveF1OfTheSceneMap)
{
    if (::testing::Test::HasFatalFailure())
        return;
    // radar-map --scene: the drive simulated at the module's frame rate, per-ramp processing.
    const mapping::MappingParams params = paramsFor(scenePath(GetParam()));
    auto sceneMapper = mapping::makeMapper(mapping::Algorithm::Radar, params);
    mapapp::InputStats sceneStats;
    std::string error;
    ASSERT_TRUE(mapapp::mapScene(scenePath(GetParam()), {}, 0, true, *sceneMapper, sceneStats, error)) << error;
    const Scored scene = score(scenePath(GetParam()), params, *sceneMapper);

    // As many frames as radar-map --scene simulates: the whole drive, one frame period apart.
    const std::uint64_t frames = sceneStats.frames;
    const Scored ifMap = mapRecorded(recordDrive("if", frames));
    const Scored spectrumMap = mapRecorded(recordDrive("spectrum", frames));
    std::printf("%s: F1 scene %.3f (P %.3f R %.3f), IF %.3f (P %.3f R %.3f), spectrum %.3f (P %.3f R %.3f)\n",
                GetParam().c_str(), scene.f1(), scene.precision, scene.recall, ifMap.f1(), ifMap.precision, ifMap.recall,
                spectrumMap.f1(), spectrumMap.precision, spectrumMap.recall);
    EXPECT_NEAR(ifMap.f1(), scene.f1(), 0.05) << "IF recording of the drive";
    EXPECT_NEAR(spectrumMap.f1(), scene.f1(), 0.05) << "spectrum recording of the drive";
}

INSTANTIATE_TEST_SUITE_P(Scenes, DriveMap, ::testing::Values("corridor-drive", "entrance-hall"),
                         [](const auto &info) {
                             std::string name = info.param;
                             name.erase(std::remove(name.begin(), name.end(), '-'), name.end());
                             return name;
                         });
