// The sync client's device API (driver/syncclient/syncdevices.h) against the real server with the
// simulator: moves that wait for arrival, simulator hand steps that the next collected frames
// show, device presence, and the refusals a user sees.
#include "testserver.h"

#include "jsonparse.h"
#include "syncdevices.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace {

using radar::client::SyncDevices;

radar::server::ServerOptions simOptions(const std::string &scene = "lab-reflector.json")
{
    radar::server::ServerOptions o;
    o.backend = "sim";
    o.scenePath = std::string(RADAR_SOURCE_DIR) + "/resources/scenes/" + scene;
    return o;
}

double binM(SyncDevices &d)
{
    std::string json, error;
    EXPECT_TRUE(d.derivedJson(-1, json, error)) << error;
    nlohmann::json j;
    EXPECT_TRUE(radar::parseJson(json, j, error)) << error;
    return j.value("bin_m", 0.0);
}

// Range of the strongest bin from 0.8 m to 8 m (the scene's wall at 12 m is stronger).
double peakRange(const radar::Frame &f, double bin)
{
    const auto &db = f.spectrumDb;
    const auto from = std::min(db.size(), static_cast<std::size_t>(0.8 / bin));
    const auto to = std::min(db.size(), static_cast<std::size_t>(8.0 / bin));
    const auto it = std::max_element(db.begin() + static_cast<std::ptrdiff_t>(from), db.begin() + static_cast<std::ptrdiff_t>(to));
    return static_cast<double>(it - db.begin()) * bin;
}

float peakLevel(const radar::Frame &f)
{
    return *std::max_element(f.spectrumDb.begin() + 4, f.spectrumDb.end());
}

} // namespace

TEST(SyncDevices, PresenceTellsTheBackendsApart)
{
    radar::test::TestServer sim(simOptions());
    auto c = sim.connect();
    SyncDevices d(c);
    radar::client::DevicePresence p;
    std::string error;
    ASSERT_TRUE(d.presence(p, error)) << error;
    EXPECT_EQ(p.model, "Lambda-SIM");
    EXPECT_TRUE(p.panTilt);
    EXPECT_TRUE(p.stage);
    EXPECT_TRUE(p.simulation);

    radar::test::TestServer fake;
    auto cf = fake.connect();
    SyncDevices df(cf);
    ASSERT_TRUE(df.presence(p, error)) << error;
    EXPECT_EQ(p.model, "Lambda-FAKE");
    EXPECT_TRUE(p.panTilt);
    EXPECT_FALSE(p.simulation);
    EXPECT_FALSE(df.setSample(std::nullopt, error));
    EXPECT_NE(error.find("-241"), std::string::npos) << error;
    radar::client::SensorPlacement at;
    EXPECT_FALSE(df.sensorPlacement(at, error));
    EXPECT_NE(error.find("-241"), std::string::npos) << error;
}

TEST(SyncDevices, PanTiltMoveWaitsUntilFramesShowTheNewAngles)
{
    radar::test::TestServer s(simOptions());
    auto c = s.connect();
    SyncDevices d(c);
    std::string error;
    std::vector<radar::Frame> frames;
    ASSERT_TRUE(d.collect(radar::FrameKind::If, 2, frames, error)) << error;
    const auto before = frames.back().seq;
    // 40 deg of pan at 60 deg/s: about 0.7 s of motion, frames meanwhile show it moving.
    ASSERT_TRUE(d.movePanTilt(30.0, -10.0, error)) << error;
    ASSERT_TRUE(d.collect(radar::FrameKind::If, 5, frames, error)) << error;
    ASSERT_EQ(frames.size(), 5u);
    EXPECT_GT(frames.front().seq, before + 100); // 0.7 s at ~250 frames/s went by
    for (std::size_t i = 0; i < frames.size(); ++i) {
        EXPECT_FLOAT_EQ(frames[i].panDeg, 30.0f);
        EXPECT_FLOAT_EQ(frames[i].tiltDeg, -10.0f);
        if (i > 0) {
            EXPECT_EQ(frames[i].seq, frames[i - 1].seq + 1); // consecutive
        }
    }
    double pan = 0, tilt = 0;
    ASSERT_TRUE(d.panTilt(pan, tilt, error)) << error;
    EXPECT_DOUBLE_EQ(pan, 30.0);
    EXPECT_DOUBLE_EQ(tilt, -10.0);
}

TEST(SyncDevices, MovesOutOfRangeAreRefusedWithTheLimits)
{
    radar::test::TestServer s(simOptions());
    auto c = s.connect();
    SyncDevices d(c);
    std::string error;
    EXPECT_FALSE(d.movePanTilt(200.0, 0.0, error));
    EXPECT_NE(error.find("pan 200"), std::string::npos) << error;
    EXPECT_NE(error.find("-222"), std::string::npos) << error;
    EXPECT_FALSE(d.moveStage(5.0, error));
    EXPECT_NE(error.find("-222"), std::string::npos) << error;
    EXPECT_TRUE(c.isConnected());
}

TEST(SyncDevices, SlowMoveTimesOutWithASentenceAndClosesTheConnection)
{
    radar::test::TestServer s(simOptions());
    auto c = s.connect();
    SyncDevices d(c);
    std::string error;
    // 180 deg at 60 deg/s takes 3 s; allow 0.3 s.
    EXPECT_FALSE(d.movePanTilt(180.0, 0.0, error, 300));
    EXPECT_NE(error.find("did not finish within 0.3 s"), std::string::npos) << error;
    EXPECT_FALSE(c.isConnected()); // its *OPC? answer is still to come: out of step
}

TEST(SyncDevices, StageMoveArrives)
{
    radar::test::TestServer s(simOptions());
    auto c = s.connect();
    SyncDevices d(c);
    std::string error;
    ASSERT_TRUE(d.moveStage(0.5, error)) << error; // 2 s at 0.25 m/s
    double at = 0;
    ASSERT_TRUE(d.stagePosition(at, error)) << error;
    EXPECT_DOUBLE_EQ(at, 0.5);
}

TEST(SyncDevices, SensorPlacementShowsOnTheVeryFirstCollectedFrame)
{
    radar::test::TestServer s(simOptions()); // reflector 3 m ahead of the sensor at x = 0
    auto c = s.connect();
    SyncDevices d(c);
    std::string error;
    const double bin = binM(d);
    ASSERT_GT(bin, 0.0);
    std::vector<radar::Frame> frames;
    ASSERT_TRUE(d.collect(radar::FrameKind::Spectrum, 3, frames, error)) << error;
    EXPECT_NEAR(peakRange(frames.front(), bin), 3.0, 2 * bin);
    radar::client::SensorPlacement at;
    ASSERT_TRUE(d.sensorPlacement(at, error)) << error; // the scene's start
    EXPECT_DOUBLE_EQ(at.x, 0.0);
    EXPECT_DOUBLE_EQ(at.z, 1.3);
    for (double x : {1.0, 0.0, 1.5}) { // repeatedly, so a stale frame would show
        ASSERT_TRUE(d.placeSensor({x, 0.0, 1.3, 0.0}, error)) << error;
        ASSERT_TRUE(d.sensorPlacement(at, error)) << error;
        EXPECT_DOUBLE_EQ(at.x, x);
        ASSERT_TRUE(d.collect(radar::FrameKind::Spectrum, 3, frames, error)) << error;
        for (const auto &f : frames)
            EXPECT_NEAR(peakRange(f, bin), 3.0 - x, 2 * bin) << "x " << x << " seq " << f.seq;
    }
}

TEST(SyncDevices, SampleAcrossTheBeamWeakensTheReflector)
{
    radar::test::TestServer s(simOptions("materials-bench.json")); // reflector 5 m, sample 3 m
    auto c = s.connect();
    SyncDevices d(c);
    std::string error;
    std::vector<radar::Frame> air, brick;
    ASSERT_TRUE(d.collect(radar::FrameKind::Spectrum, 1, air, error)) << error;
    ASSERT_TRUE(d.setSample("brick", error)) << error;
    ASSERT_TRUE(d.collect(radar::FrameKind::Spectrum, 1, brick, error)) << error;
    // Brick passes -8.3 dB two-way: its own echo at 3 m is now the strongest, the reflector weaker.
    const double bin = binM(d);
    const auto level = [bin](const radar::Frame &f, double r) { return f.spectrumDb[static_cast<std::size_t>(std::lround(r / bin))]; };
    EXPECT_LT(level(brick.front(), 5.0), level(air.front(), 5.0) - 4.0);
    EXPECT_GT(peakLevel(brick.front()), level(brick.front(), 5.0));
    EXPECT_FALSE(d.setSample("unobtainium", error));
    EXPECT_NE(error.find("unobtainium"), std::string::npos) << error;
    ASSERT_TRUE(d.setSample(std::nullopt, error)) << error;
}

TEST(SyncDevices, CollectRefusesNoFramesAndRestoresAcquisition)
{
    radar::test::TestServer s(simOptions());
    auto c = s.connect();
    SyncDevices d(c);
    std::string error;
    std::vector<radar::Frame> frames;
    EXPECT_FALSE(d.collect(radar::FrameKind::If, 0, frames, error));
    EXPECT_NE(error.find("at least 1"), std::string::npos) << error;
    ASSERT_TRUE(d.collect(radar::FrameKind::If, 1, frames, error)) << error;
    EXPECT_EQ(radar::test::q(c, "INIT:CONT?"), "1");
    d.restoreAcquisition();
    EXPECT_EQ(radar::test::q(c, "INIT:CONT?"), "0");
}

TEST(SyncDevices, ConfigurationAppliesAsOneChange)
{
    radar::test::TestServer s(simOptions());
    auto c = s.connect();
    SyncDevices d(c);
    std::string error, before, after;
    ASSERT_TRUE(d.configJson(-1, before, error)) << error;
    ASSERT_TRUE(d.applyConfig(R"({"samples":512,"divider":4,"window":"HANN"})", error)) << error;
    ASSERT_TRUE(d.configJson(-1, after, error)) << error;
    nlohmann::json a = nlohmann::json::parse(after), b = nlohmann::json::parse(before);
    EXPECT_EQ(a["samples"], 512);
    EXPECT_EQ(a["config_id"].get<int>(), b["config_id"].get<int>() + 1);
    std::string old;
    ASSERT_TRUE(d.configJson(b["config_id"].get<int>(), old, error)) << error;
    EXPECT_EQ(nlohmann::json::parse(old)["samples"], b["samples"]);
    EXPECT_FALSE(d.applyConfig(R"({"samples":99999})", error));
    EXPECT_NE(error.find("refused the configuration"), std::string::npos) << error;
}
