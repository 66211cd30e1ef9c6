// RadarDevices::movePanTilt trusts a frame, not *OPC?: a unit that lags is waited out, one that
// never gets there fails at the timeout with the angles it reported (a scripted server, since
// the simulator's unit always arrives).
#include "laggingptuserver.h"
#include "radarclient.h"
#include "radardevices.h"
#include "waitfor.h"

#include <QSignalSpy>

#include <gtest/gtest.h>

using namespace radar;
using namespace radar::client;

namespace {

class PtuArrival : public ::testing::Test {
protected:
    void SetUp() override
    {
        client.connectToServer("127.0.0.1", server.port());
        ASSERT_TRUE(test::waitFor([&] { return client.state() == RadarClient::State::Connected; }, 5000)) << client.stateReason().toStdString();
    }
    bool await(DeviceCall *call)
    {
        QSignalSpy spy(call, &DeviceCall::finished);
        return spy.wait(15000) || call->isFinished();
    }
    test::LaggingPtuServer server;
    RadarClient client;
    RadarDevices devices{&client};
};

} // namespace

TEST_F(PtuArrival, AUnitThatLagsBehindItsOpcIsWaitedForOnFreshFrames)
{
    server.lagFrames = 3;
    DeviceCall *move = devices.movePanTilt(30.0, -10.0, 10000);
    ASSERT_TRUE(await(move));
    EXPECT_TRUE(move->ok()) << move->error().toStdString();
    EXPECT_EQ(server.framesServed, 4); // three frames with the old angles, then the arrival
}

TEST_F(PtuArrival, AUnitThatNeverArrivesFailsAtTheTimeoutNamingWhatItReported)
{
    server.lagFrames = -1;
    DeviceCall *move = devices.movePanTilt(30.0, -10.0, 800);
    ASSERT_TRUE(await(move));
    EXPECT_FALSE(move->ok());
    const std::string error = move->error().toStdString();
    EXPECT_NE(error.find("reported pan 0.00 deg, tilt 0.00 deg"), std::string::npos) << error;
    EXPECT_NE(error.find("move to pan 30 deg, tilt -10 deg"), std::string::npos) << error;
    EXPECT_NE(error.find("0.8 s"), std::string::npos) << error;
    EXPECT_GT(server.framesServed, 1); // it kept looking until the time was up
}
