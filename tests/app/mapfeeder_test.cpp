// The live map's feeder (issue 13): a recording replayed through the session's sinks maps cell
// for cell as radar-map --recording maps it; frames without a pose are counted, not mapped; and
// the pose-health states.
#include "mapfeeder.h"
#include "posehealth.h"
#include "replaycontroller.h"
#include "session.h"

#include "configjson.h"
#include "mapinputs.h"
#include "recorder.h"
#include "simulator.h"

#include <QTemporaryDir>

#include "samemap.h"
#include "waitfor.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

using namespace radar;
using namespace radar::workbench;
using radar::test::waitFor;

namespace {

// corridor-drive at 20 frames/s (its sweeper swings the beam), IF frames as the server stamps
// them, and `poseless` frames without a pose at the end.
void recordCorridor(const std::string &path, int poseless, int &withPose)
{
    sim::Scene scene;
    std::string error;
    ASSERT_TRUE(sim::loadSceneFile(std::string(RADAR_SOURCE_DIR) + "/resources/scenes/corridor-drive.json", scene, error)) << error;
    sim::Simulator simulator(scene);
    const RadarConfig config;
    const DerivedParams derived = derive(config);
    recording::Recorder rec;
    ASSERT_TRUE(rec.create(path, recording::SessionInfo{})) << rec.lastError();
    ASSERT_TRUE(rec.addConfig(1, toJson(config, 1).dump(), toJson(derived).dump())) << rec.lastError();
    const sim::SensorState base = simulator.initialState();
    const double hz = 20;
    withPose = static_cast<int>(std::floor(simulator.trajectoryDuration() * hz)) + 1;
    std::uint64_t seq = 0;
    for (int i = 0; i < withPose + poseless; ++i) {
        const double t = std::min(i, withPose - 1) / hz;
        const sim::SensorState s = simulator.trajectoryState(t, base);
        Frame f;
        f.seq = ++seq;
        f.tNs = 1'000'000'000ull + seq * 1'000'000ull;
        f.kind = FrameKind::If;
        f.configId = 1;
        simulator.acquire(config, derived, t, s, f.ifCodes);
        if (i < withPose) {
            f.pose = {float(s.x), float(s.y), float(s.z), float(s.headingDeg)};
            f.sweeperDeg = float(s.sweeperDeg);
        }
        ASSERT_TRUE(rec.writeFrame(f)) << rec.lastError();
    }
    ASSERT_TRUE(rec.close()) << rec.error();
}

} // namespace

TEST(MapFeeder, ReplayedRecordingMapsCellForCellAsRadarMapRecording)
{
    QTemporaryDir dir;
    const std::string path = dir.filePath("corridor.sqlite").toStdString();
    int withPose = 0;
    recordCorridor(path, 9, withPose);
    if (HasFatalFailure())
        return;

    Session session;
    MapFeeder feeder;
    session.addSink(&feeder);
    Options o;
    o.source = Options::Source::Replay;
    o.replayPath = QString::fromStdString(path);
    QString error;
    ASSERT_TRUE(session.start(o, error)) << error.toStdString();
    ASSERT_TRUE(session.replay()->isOpen());
    session.replay()->setSpeed(0); // as fast as possible: the display skips, the map must not
    const std::uint64_t total = static_cast<std::uint64_t>(withPose) + 9;
    ASSERT_TRUE(waitFor([&] { return feeder.counters().received >= total; }, 60000)) << feeder.counters().received;
    session.replay()->setPlaying(false);
    ASSERT_TRUE(feeder.waitIdle(60000));
    const MapFeeder::Counters c = feeder.counters();
    EXPECT_EQ(c.mapped, static_cast<std::uint64_t>(withPose));
    EXPECT_EQ(c.noPose, 9u);
    EXPECT_EQ(c.rejected, 0u);

    // radar-map --recording's code with the feeder's parameters.
    const mapping::MappingParams params = feeder.effectiveParams();
    auto batch = mapping::makeMapper(feeder.settings().algorithm, params);
    mapapp::InputStats stats;
    std::string why;
    ASSERT_TRUE(mapapp::mapRecording(path, true, *batch, stats, why)) << why;
    EXPECT_EQ(stats.skipped, 9u);

    test::expectSameMap(feeder.mapper()->snapshot(), batch->snapshot(), 100);
}

TEST(MapFeeder, RangeLimitsComeFromTheDerivedParameters)
{
    MapFeeder feeder;
    RadarConfig config;
    config.adc.samples = config.adc.samples / 2; // another sample rate: other band edges
    const DerivedParams derived = derive(config);
    feeder.setConfiguration(config, 3, derived);
    ASSERT_TRUE(feeder.waitIdle(10000));
    ASSERT_TRUE(feeder.mapper());
    EXPECT_DOUBLE_EQ(feeder.effectiveParams().rangeMinM, derived.rangeMinM);
    EXPECT_DOUBLE_EQ(feeder.effectiveParams().rangeMaxM, derived.rangeMaxM);
    EXPECT_DOUBLE_EQ(feeder.mapper()->params().rangeMaxM, derived.rangeMaxM);

    MapFeeder::Settings s = feeder.settings();
    s.params.cosExponent = -1;
    QString error;
    EXPECT_FALSE(feeder.setSettings(s, error));
    EXPECT_FALSE(error.isEmpty());
    EXPECT_EQ(feeder.settings().params.cosExponent, mapping::MappingParams{}.cosExponent) << "refused: nothing changed";
    s = feeder.settings();
    s.algorithm = mapping::Algorithm::LogOdds;
    ASSERT_TRUE(feeder.setSettings(s, error)) << error.toStdString();
    feeder.reset();
    ASSERT_TRUE(feeder.waitIdle(10000));
    EXPECT_EQ(feeder.mapper()->algorithm(), mapping::Algorithm::LogOdds);
}

TEST(PoseHealth, FreshStaleAndUnknown)
{
    PoseHealth h;
    Frame f;
    EXPECT_EQ(h.state(0), PoseHealth::State::Unknown) << "no pose yet";
    h.note(f, 0);
    EXPECT_EQ(h.state(10), PoseHealth::State::Unknown) << "NaN pose";
    f.pose = {1.0f, 2.0f, 0.0f, 90.0f};
    h.note(f, 1000);
    EXPECT_EQ(h.state(1000), PoseHealth::State::Fresh);
    EXPECT_EQ(h.state(1500), PoseHealth::State::Fresh) << "0.5 s is still fresh";
    EXPECT_EQ(h.state(1501), PoseHealth::State::Stale);
    h.note(f, 1400); // the same pose again: no news
    EXPECT_EQ(h.state(1600), PoseHealth::State::Stale);
    f.sweeperDeg = 10; // the beam moved
    h.note(f, 1700);
    EXPECT_EQ(h.state(2100), PoseHealth::State::Fresh);
    EXPECT_EQ(h.ageMs(2100), 400);
    f.pose.x = std::nanf("");
    h.note(f, 2200);
    EXPECT_EQ(h.state(2200), PoseHealth::State::Unknown) << "the newest pose is unknown";
}
