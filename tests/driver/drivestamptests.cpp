// A simulated drive through the server (issue 13): every frame carries the pose and the sweeper
// angle the simulator used, and with simulated time the trajectory advances with the frames.
#include "testserver.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <vector>

using namespace radar;
using namespace radar::test;

namespace {

// corridor-drive.json: x = 1 + 0.5 t along y = 1.25 for 50 s, the sweeper 80 sin(2 pi t / 5).
constexpr double kStartX = 1.0, kSpeed = 0.5, kAmplitude = 80.0, kPeriod = 5.0;

server::ServerOptions corridor(bool simulatedTime)
{
    server::ServerOptions o;
    o.backend = "sim";
    o.scenePath = std::string(RADAR_SOURCE_DIR) + "/resources/scenes/corridor-drive.json";
    o.fast = true;
    o.simulatedTime = simulatedTime;
    return o;
}

std::vector<Frame> driveFrames(client::SyncClient &c, std::size_t count)
{
    cmd(c, "SIM:DRIV ON");
    cmd(c, "INIT:CONT ON");
    std::vector<Frame> frames{frame(c, "FETC:IF?")};
    while (frames.size() < count && !::testing::Test::HasFailure())
        frames.push_back(frame(c, "FETC:IF? " + std::to_string(frames.back().seq)));
    cmd(c, "INIT:CONT OFF");
    // A frame taken before the drive started (held in the ring) has no pose.
    while (!frames.empty() && !frames.front().pose.known())
        frames.erase(frames.begin());
    return frames;
}

} // namespace

TEST(DriveStamping, FramesCarryTheTrajectorysSweeperAngle)
{
    TestServer s(corridor(true)); // simulated time: 200 frames sweep the beam over 0.8 s of drive
    ASSERT_TRUE(s.started);
    auto c = s.connect();
    const std::vector<Frame> frames = driveFrames(c, 200);
    double lowest = 1e9, highest = -1e9;
    for (const Frame &f : frames) {
        ASSERT_TRUE(f.pose.known()) << "seq " << f.seq;
        // The drive time from the pose, the sweeper angle from the drive time: both from the
        // one state the simulator used.
        const double t = (f.pose.x - kStartX) / kSpeed;
        const double expected = kAmplitude * std::sin(2.0 * M_PI * t / kPeriod);
        EXPECT_NEAR(f.sweeperDeg, expected, 0.05) << "seq " << f.seq << " at drive time " << t << " s";
        lowest = std::min(lowest, double(f.sweeperDeg));
        highest = std::max(highest, double(f.sweeperDeg));
    }
    EXPECT_GT(highest - lowest, 20.0) << "the sweeper moves during the drive";
}

TEST(DriveStamping, SimulatedTimeAdvancesTheDriveByOneFramePeriodPerFrame)
{
    TestServer s(corridor(true));
    ASSERT_TRUE(s.started);
    auto c = s.connect();
    const double period = nlohmann::json::parse(q(c, "CONF:DER?"))["frame_period_s"].get<double>();
    const std::vector<Frame> frames = driveFrames(c, 1500);
    ASSERT_GE(frames.size(), 2u);
    const Frame &a = frames[1], &b = frames.back();
    ASSERT_TRUE(a.pose.known() && b.pose.known());
    // Unpaced, 1500 frames take far less wall time than 1500 frame periods; in simulated time the
    // robot still moves by exactly that many periods.
    const double expected = kSpeed * period * static_cast<double>(b.seq - a.seq);
    EXPECT_NEAR(b.pose.x - a.pose.x, expected, 0.01 * expected + 1e-4);
    const double t = (b.pose.x - kStartX) / kSpeed;
    EXPECT_NEAR(b.sweeperDeg, kAmplitude * std::sin(2.0 * M_PI * t / kPeriod), 0.05);
}
