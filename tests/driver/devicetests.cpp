// Integration tests of lambda-radard's motion devices on loopback: the pose, the pan-tilt
// unit, the sweeper and the linear stage, and how frames carry them (protocol.md).
#include "testserver.h"

#include "derivedparams.h"
#include "radarconfig.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

using namespace radar;
using namespace radar::test;

TEST(Server, PoseIsStampedOnFrames)
{
    TestServer s;
    auto c = s.connect();
    Frame f0 = frame(c, "MEAS:IF?");
    EXPECT_FALSE(f0.pose.known());
    EXPECT_EQ(q(c, "POSE?"), "NAN,NAN,NAN,NAN");
    cmd(c, "POSE 1.5,-2,0.3,90");
    EXPECT_EQ(q(c, "POSE?"), "1.5,-2,0.3,90");
    Frame f = frame(c, "MEAS:IF?");
    EXPECT_FLOAT_EQ(f.pose.x, 1.5f);
    EXPECT_FLOAT_EQ(f.pose.y, -2.0f);
    EXPECT_FLOAT_EQ(f.pose.z, 0.3f);
    EXPECT_FLOAT_EQ(f.pose.headingDeg, 90.0f);
    EXPECT_EQ(cmdCode(c, "POSE 1,2,3"), -109);
    EXPECT_EQ(cmdCode(c, "POSE 1,2,3,x"), -104);
}

TEST(Server, PoseAgeTellsARepeatedPoseFromAStoppedOne)
{
    TestServer s;
    auto c = s.connect();
    EXPECT_EQ(q(c, "POSE:AGE?"), "NAN") << "no pose given yet";
    cmd(c, "POSE 1,2,0,90");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const double before = std::stod(q(c, "POSE:AGE?"));
    EXPECT_GE(before, 0.3);
    EXPECT_LT(before, 30.0);
    cmd(c, "POSE 1,2,0,90"); // the same pose again: a parked robot's localisation
    const double after = std::stod(q(c, "POSE:AGE?"));
    EXPECT_LT(after, before) << "a repeated POSE is a new pose";
    EXPECT_EQ(cmdCode(c, "POSE:AGE 3"), -113) << "a query only";
    EXPECT_LT(queryCode(c, "POSE:AGE? 1"), 0);
}

TEST(Server, PoseAgeIsZeroWhileADriveStampsItsOwnPose)
{
    server::ServerOptions o;
    o.backend = "sim";
    o.scenePath = std::string(RADAR_SOURCE_DIR) + "/resources/scenes/corridor-drive.json";
    TestServer s(o);
    auto c = s.connect();
    cmd(c, "POSE 1,2,0,90");
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    cmd(c, "SIM:DRIV ON");
    EXPECT_EQ(q(c, "POSE:AGE?"), "0.000");
    cmd(c, "SIM:DRIV OFF");
    EXPECT_GE(std::stod(q(c, "POSE:AGE?")), 0.1) << "back to the pose POSE gave";
}

TEST(Server, OpcWaitsForMotionAndFramesCarryTheAngles)
{
    TestServer s;
    auto c = s.connect();
    frame(c, "MEAS:IF?"); // the first acquisition plans the FFT: out of the timed part below
    cmd(c, "PTU:PAN 30"); // half a second at 60 deg/s
    Frame moving = frame(c, "MEAS:IF?");
    EXPECT_LT(moving.panDeg, 30.0f) << "the pan-tilt unit moves at a finite speed";
    EXPECT_EQ(q(c, "*OPC?"), "1");
    Frame there = frame(c, "MEAS:IF?");
    EXPECT_FLOAT_EQ(there.panDeg, 30.0f);
    EXPECT_EQ(q(c, "PTU:PAN?"), "30");
    cmd(c, "PTU:TILT -10;:SWE:ANGL 20;:STAG:POS 0.05;*WAI");
    Frame f = frame(c, "MEAS:IF?");
    EXPECT_FLOAT_EQ(f.tiltDeg, -10.0f);
    EXPECT_FLOAT_EQ(f.sweeperDeg, 20.0f);
    EXPECT_EQ(cmdCode(c, "PTU:PAN 400"), -222);
    EXPECT_EQ(cmdCode(c, "SWE:SCAN 30"), -109);
    cmd(c, "SWE:SCAN 30,2");
    EXPECT_EQ(q(c, "SWE:SCAN?"), "1");
    cmd(c, "SWE:SCAN OFF");
    EXPECT_EQ(q(c, "SWE:SCAN?"), "0");
}

TEST(Server, LinearStageMovesTheSensorTowardsTheTargets)
{
    TestServer s;
    auto c = s.connect();
    double binM = derive(RadarConfig{}).binM;
    auto before = nlohmann::json::parse(q(c, "MEAS:TARG?"));
    cmd(c, "STAG:POS 0.5");
    EXPECT_EQ(q(c, "*OPC?"), "1");
    auto after = nlohmann::json::parse(q(c, "MEAS:TARG?"));
    ASSERT_GE(before["targets"].size(), 1u);
    ASSERT_GE(after["targets"].size(), 1u);
    // The fake's strongest reflector is at 5 m from the stage's zero: 0.5 m of travel brings it
    // to 4.5 m, which sub-bin refinement resolves well inside half a bin.
    EXPECT_NEAR(before["targets"][0]["range_m"].get<double>(), 5.0, binM / 2);
    EXPECT_NEAR(after["targets"][0]["range_m"].get<double>(), 4.5, binM / 2);
}

TEST(Server, SweeperScanShowsOnFrames)
{
    TestServer s;
    auto c = s.connect();
    cmd(c, "SWE:SCAN 40,0.5");
    float lo = 1e9f, hi = -1e9f;
    for (int i = 0; i < 40; ++i) {
        Frame f = frame(c, "MEAS:IF?");
        lo = std::min(lo, f.sweeperDeg);
        hi = std::max(hi, f.sweeperDeg);
        EXPECT_LE(std::fabs(f.sweeperDeg), 40.0f + 1e-3f);
        std::this_thread::sleep_for(std::chrono::milliseconds(15));
    }
    EXPECT_GT(hi - lo, 40.0f) << "a 0.5 s period sine of 40 deg sampled over 0.6 s";
    cmd(c, "SWE:SCAN OFF");
    Frame a = frame(c, "MEAS:IF?");
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    Frame b = frame(c, "MEAS:IF?");
    EXPECT_FLOAT_EQ(a.sweeperDeg, b.sweeperDeg) << "stopped where the scan left it";
}
