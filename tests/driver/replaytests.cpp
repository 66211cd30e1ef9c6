// The replay backend: a recording written with core/recording's Recorder, served through the
// protocol with its own configurations, codes and poses.
#include "testserver.h"

#include "configjson.h"
#include "recorder.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

using namespace radar;
using namespace radar::test;

namespace {

std::string writeRecording(std::uint64_t jumpAt = ~0ULL, const std::string &name = "driver-replay-test.sqlite")
{
    std::string path = std::string(RADAR_BINARY_DIR) + "/" + name;
    std::filesystem::remove(path);
    recording::Recorder rec;
    recording::SessionInfo session;
    session.idn = "test,Lambda-FAKE,0,0";
    EXPECT_TRUE(rec.create(path, session)) << rec.lastError();
    RadarConfig a, b;
    b.adc.samples = 256;
    b.processing.window = WindowKind::Hann;
    EXPECT_TRUE(rec.addConfig(7, toJson(a, 7).dump(), toJson(derive(a)).dump())) << rec.lastError();
    EXPECT_TRUE(rec.addConfig(9, toJson(b, 9).dump(), toJson(derive(b)).dump())) << rec.lastError();
    for (int i = 0; i < 20; ++i) {
        Frame f;
        f.seq = static_cast<std::uint64_t>(100 + i);
        f.tNs = 1'700'000'000'000'000'000ull + static_cast<std::uint64_t>(i) * 4'000'000ull;
        if (static_cast<std::uint64_t>(i) >= jumpAt) // a clock that leapt 1e18 ns (31 years) ahead
            f.tNs += 1'000'000'000'000'000'000ull;
        f.configId = i < 10 ? 7 : 9;
        f.kind = FrameKind::If;
        f.ifCodes.assign(i < 10 ? 288 : 256, static_cast<std::int16_t>(i));
        f.pose.x = static_cast<float>(i);
        f.pose.y = 2.0f;
        f.pose.z = 0.5f;
        f.pose.headingDeg = 45.0f;
        f.panDeg = 10.0f;
        EXPECT_TRUE(rec.writeFrame(f)) << rec.lastError();
    }
    EXPECT_TRUE(rec.close()) << rec.error();
    return path;
}

} // namespace

TEST(ReplayBackend, ServesTheRecordingWithItsConfigurationsAndPoses)
{
    server::ServerOptions o;
    o.backend = "replay";
    o.recordingPath = writeRecording();
    o.fast = true;
    TestServer s(o);
    ASSERT_TRUE(s.started);
    auto c = s.connect();
    std::string answer, error;
    ASSERT_TRUE(c.query("*IDN?", answer, error)) << error;
    EXPECT_NE(answer.find(",Lambda-REPLAY,"), std::string::npos);
    ASSERT_TRUE(c.command("INIT:CONT ON", error)) << error;
    std::map<std::int16_t, Frame> byValue;
    Frame f;
    ASSERT_TRUE(c.queryFrame("FETC:IF? 0", f, error)) << error;
    std::uint64_t last = f.seq;
    byValue[f.ifCodes.at(0)] = f;
    while (byValue.size() < 20) {
        ASSERT_TRUE(c.queryFrame("FETC:IF? " + std::to_string(last), f, error)) << error;
        last = f.seq;
        byValue[f.ifCodes.at(0)] = f;
    }
    for (auto &[value, frame] : byValue) {
        std::size_t expected = value < 10 ? 288u : 256u;
        EXPECT_EQ(frame.ifCodes.size(), expected) << "frame " << value << " keeps its recorded configuration";
        EXPECT_FLOAT_EQ(frame.pose.x, static_cast<float>(value));
        EXPECT_FLOAT_EQ(frame.panDeg, 10.0f);
    }
    EXPECT_NE(byValue[3].configId, byValue[13].configId);
    EXPECT_FALSE(c.command("CONF:ADC:SAMP 100", error));
    EXPECT_EQ(errorCode(error), -221) << error;
    ASSERT_TRUE(c.query("CONF:ALL?", answer, error));
    auto j = nlohmann::json::parse(answer);
    EXPECT_TRUE(j["samples"] == 288 || j["samples"] == 256);
}

TEST(ReplayBackend, MissingRecordingFailsToStart)
{
    server::ServerOptions o;
    o.backend = "replay";
    o.recordingPath = "/nonexistent/recording.sqlite";
    o.port = 0;
    o.quiet = true;
    server::RadarServer srv(o);
    std::string error;
    EXPECT_FALSE(srv.start(error));
    EXPECT_FALSE(error.empty());
}

// A recording whose clock leaps 31 years forward at frame 10 is served at its pace all the
// same (the leap shortened to one frame period): before, the server waited for the leap and
// served nothing from frame 10 on, forever. Real-time pace (4 ms frames), not as fast as possible.
TEST(ReplayBackend, TimeJumpInTheRecordingDoesNotStopServing)
{
    server::ServerOptions o;
    o.backend = "replay";
    o.recordingPath = writeRecording(10, "driver-replay-jump.sqlite");
    o.fast = false;
    TestServer s(o);
    ASSERT_TRUE(s.started);
    auto c = s.connect();
    std::string error;
    ASSERT_TRUE(c.command("INIT:CONT ON", error)) << error;
    std::set<std::int16_t> values;
    Frame f;
    ASSERT_TRUE(c.queryFrame("FETC:IF? 0", f, error)) << error;
    std::uint64_t last = f.seq, lastT = f.tNs;
    values.insert(f.ifCodes.at(0));
    // 40 frames: every recorded one, in the second pass too. FETC waits at most 2 s for a frame.
    for (int i = 0; i < 40; ++i) {
        ASSERT_TRUE(c.queryFrame("FETC:IF? " + std::to_string(last), f, error))
            << error << " (after " << values.size() << " distinct frames)";
        EXPECT_GT(f.tNs, lastT);
        EXPECT_LT(f.tNs - lastT, 10'000'000'000ull) << "the wire saw the leap";
        last = f.seq;
        lastT = f.tNs;
        values.insert(f.ifCodes.at(0));
    }
    EXPECT_EQ(values.size(), 20u);
}
