// The pose health with the server's word on the pose's age (POSE:AGE?): a parked robot whose
// localisation repeats its pose reads fresh, a localisation that stopped reads stale, and an
// older server without the query leaves the pose health watching the pose change.

#include "poseagepoller.h"
#include "posehealth.h"
#include "radarclient.h"
#include "radarserver.h"
#include "waitfor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

using namespace radar;
using namespace radar::workbench;
using radar::test::waitFor;

TEST(PoseHealth, TheServersAgeTellsAParkedRobotFromAStoppedLocalisation)
{
    PoseHealth h;
    Frame f;
    f.pose = {1.0f, 2.0f, 0.0f, 90.0f};
    h.note(f, 0);
    h.note(f, 2000); // the same pose for 2 s
    EXPECT_EQ(h.state(2000), PoseHealth::State::Stale) << "without the server's word";
    h.noteServerAge(0.1, 2000); // ... but the robot sent it 0.1 s ago
    EXPECT_EQ(h.state(2000), PoseHealth::State::Fresh);
    EXPECT_EQ(h.ageMs(2300), 400);
    EXPECT_EQ(h.state(2400), PoseHealth::State::Fresh);
    EXPECT_EQ(h.state(2401), PoseHealth::State::Stale) << "0.5 s after it was given";
    h.noteServerAge(3.0, 5000); // the localisation stopped
    EXPECT_EQ(h.state(5000), PoseHealth::State::Stale);
    EXPECT_EQ(h.ageMs(5000), 3000);
    h.noteServerAge(0.0, 6000);
    EXPECT_EQ(h.state(6000), PoseHealth::State::Fresh);
    // An answer older than a second counts no more: the pose change decides again.
    EXPECT_EQ(h.state(6000 + PoseHealth::kServerAnswerValidMs + 1), PoseHealth::State::Stale);
    h.noteServerAge(std::nullopt, 8000); // NAN: the server was given no pose
    EXPECT_EQ(h.state(8000), PoseHealth::State::Stale);
    f.pose.x = 1.5f; // a pose that changes in the frames is new whatever the server said
    h.note(f, 8100);
    h.noteServerAge(5.0, 8100);
    EXPECT_EQ(h.state(8200), PoseHealth::State::Fresh);
}

TEST(PoseAgePoller, ParsesSecondsAndNanAndRefusesTheRest)
{
    std::optional<double> a;
    EXPECT_TRUE(PoseAgePoller::parseAnswer("1.250\n", a));
    EXPECT_DOUBLE_EQ(a.value_or(-1), 1.25);
    EXPECT_TRUE(PoseAgePoller::parseAnswer("NAN", a));
    EXPECT_FALSE(a.has_value());
    for (const char *bad : {"", "-1", "x", "inf", "1,5"})
        EXPECT_FALSE(PoseAgePoller::parseAnswer(bad, a)) << bad;
}

TEST(PoseAgePoller, AsksTheServerAndDeliversItsAnswer)
{
    server::ServerOptions so;
    so.port = 0;
    so.quiet = true;
    so.backend = "fake";
    server::RadarServer server(so);
    std::string why;
    ASSERT_TRUE(server.start(why)) << why;
    client::RadarClient c;
    std::vector<std::optional<double>> answers;
    PoseAgePoller poller(&c, [&](std::optional<double> age) { answers.push_back(age); });
    c.connectToServer(QStringLiteral("127.0.0.1"), server.port());
    ASSERT_TRUE(waitFor([&] { return c.state() == client::RadarClient::State::Connected; }, 10000));
    poller.poll();
    ASSERT_TRUE(waitFor([&] { return !answers.empty(); }, 5000));
    EXPECT_FALSE(answers.back().has_value()) << "no POSE given yet: NAN";
    c.sendCommand(QStringLiteral("POSE 1,2,0,90"));
    poller.setEnabled(true); // every kIntervalMs from now on
    ASSERT_TRUE(waitFor([&] { return answers.back().has_value(); }, 5000));
    EXPECT_GE(*answers.back(), 0.0);
    EXPECT_LT(*answers.back(), 5.0);
    const std::size_t before = answers.size();
    ASSERT_TRUE(waitFor([&] { return answers.size() >= before + 2; }, 5000)) << "it keeps asking";
    EXPECT_TRUE(poller.supported());
}
