// The Qt client's device API and its Instrument against a real in-process lambda-radard (sim
// backend): signals when a move has arrived and when N frames are in, the Probe, Collect with
// the recording sink, failures told apart.
#include "qtinstrument.h"
#include "radarclient.h"
#include "radardevices.h"
#include "waitfor.h"

#include "simserver.h"

#include <QSignalSpy>

#include <gtest/gtest.h>

using namespace radar;
using namespace radar::client;
using characterization::Reply;
using characterization::Request;

namespace {

class QtInstrumentTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        ASSERT_TRUE(sim);
        client.connectToServer("127.0.0.1", sim->port());
        ASSERT_TRUE(test::waitFor([&] { return client.state() == RadarClient::State::Connected; }, 5000)) << client.stateReason().toStdString();
    }
    bool await(DeviceCall *call, int ms = 15000)
    {
        QSignalSpy spy(call, &DeviceCall::finished);
        return spy.wait(ms) || call->isFinished();
    }
    std::unique_ptr<server::RadarServer> sim = test::startSimServer();
    RadarClient client;
    RadarDevices devices{&client};
};

struct MemorySink : CollectSink {
    std::vector<Frame> frames;
    std::string json, derived;
    bool fail = false;
    bool write(const Frame &f, const std::string &j, const std::string &d, std::string &error) override
    {
        if (fail) {
            error = "disk full";
            return false;
        }
        frames.push_back(f);
        json = j;
        derived = d;
        return true;
    }
};

} // namespace

TEST_F(QtInstrumentTest, PresenceFindsTheSimulatorsDevices)
{
    DeviceCall *call = devices.presence();
    EXPECT_FALSE(call->isFinished()); // never inside the call
    ASSERT_TRUE(await(call));
    ASSERT_TRUE(call->ok()) << call->error().toStdString();
    EXPECT_EQ(call->info().model, "Lambda-SIM");
    EXPECT_TRUE(call->info().panTilt);
    EXPECT_TRUE(call->info().stage);
    EXPECT_TRUE(call->info().simulation);
}

TEST_F(QtInstrumentTest, MovePanTiltSignalsWhenArrivedAndFramesAfterItCarryTheAngles)
{
    DeviceCall *move = devices.movePanTilt(12.5, -7.0);
    QSignalSpy spy(move, &DeviceCall::finished);
    ASSERT_TRUE(spy.wait(15000));
    ASSERT_TRUE(move->ok()) << move->error().toStdString();
    DeviceCall *collect = devices.collect(FrameKind::If, 5);
    QSignalSpy progress(collect, &DeviceCall::progressed);
    ASSERT_TRUE(await(collect));
    ASSERT_TRUE(collect->ok()) << collect->error().toStdString();
    ASSERT_EQ(collect->frames().size(), 5u);
    EXPECT_EQ(progress.count(), 5);
    for (std::size_t i = 0; i < 5; ++i) {
        EXPECT_FLOAT_EQ(collect->frames()[i].panDeg, 12.5f);
        EXPECT_FLOAT_EQ(collect->frames()[i].tiltDeg, -7.0f);
        if (i > 0) {
            EXPECT_EQ(collect->frames()[i].seq, collect->frames()[i - 1].seq + 1); // consecutive
        }
    }
}

TEST_F(QtInstrumentTest, AMoveBeyondTheTravelIsRefusedWithTheCode)
{
    DeviceCall *move = devices.moveStage(50.0);
    ASSERT_TRUE(await(move));
    EXPECT_FALSE(move->ok());
    EXPECT_EQ(move->code(), -222);
    EXPECT_TRUE(move->error().contains("50")) << move->error().toStdString();
}

TEST_F(QtInstrumentTest, InstrumentProbesCollectsIntoTheSinkAndGivesSpectra)
{
    QtInstrument instrument(&devices);
    instrument.setAutoHandSteps(true);
    MemorySink sink;
    instrument.setSink(&sink);
    QSignalSpy ready(&instrument, &QtInstrument::replyReady);
    Reply reply;

    Request probe;
    probe.kind = Request::Kind::Probe;
    instrument.begin(probe);
    EXPECT_EQ(instrument.poll(reply), Reply::Status::Pending);
    ASSERT_TRUE(ready.wait(15000));
    ASSERT_EQ(instrument.poll(reply), Reply::Status::Done) << reply.reason;
    EXPECT_TRUE(reply.info.isSimulator);
    EXPECT_TRUE(reply.info.autoHandSteps);
    EXPECT_TRUE(reply.info.hasPanTilt);
    EXPECT_TRUE(reply.info.startPose.known()); // from SIM:SENS?
    EXPECT_NE(reply.info.idn.find("Lambda-SIM"), std::string::npos);

    Request collect;
    collect.kind = Request::Kind::Collect;
    collect.count = 4;
    QSignalSpy spectra(&instrument, &QtInstrument::spectrumCollected);
    instrument.begin(collect);
    ASSERT_TRUE(ready.wait(15000));
    ASSERT_EQ(instrument.poll(reply), Reply::Status::Done) << reply.reason;
    ASSERT_EQ(reply.frames.size(), 4u);
    ASSERT_EQ(sink.frames.size(), 4u);
    EXPECT_EQ(spectra.count(), 1);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(reply.frames[i].kind, FrameKind::Spectrum);
        EXPECT_FALSE(reply.frames[i].spectrumDb.empty());
        EXPECT_EQ(reply.frames[i].seq, sink.frames[i].seq); // the recorded IF frames are the spectra's
        EXPECT_EQ(sink.frames[i].kind, FrameKind::If);
    }
    EXPECT_NE(sink.json.find("config_id"), std::string::npos);
    EXPECT_NE(sink.derived.find("bin_m"), std::string::npos);
}

TEST_F(QtInstrumentTest, FailuresAreToldApart)
{
    QtInstrument instrument(&devices);
    QSignalSpy ready(&instrument, &QtInstrument::replyReady);
    Reply reply;
    Request stage;
    stage.kind = Request::Kind::MoveStage;
    stage.stageM = 50.0;
    instrument.begin(stage);
    ASSERT_TRUE(ready.wait(15000));
    EXPECT_EQ(instrument.poll(reply), Reply::Status::Refused) << reply.reason;

    MemorySink sink;
    sink.fail = true;
    instrument.setSink(&sink);
    Request collect;
    collect.kind = Request::Kind::Collect;
    collect.count = 2;
    instrument.begin(collect);
    ASSERT_TRUE(ready.wait(15000));
    EXPECT_EQ(instrument.poll(reply), Reply::Status::Failed);
    EXPECT_NE(reply.reason.find("disk full"), std::string::npos) << reply.reason;

    // A hand step waits for the UI; cancel closes it.
    Request hand;
    hand.kind = Request::Kind::HandStep;
    hand.instruction = "Put the glass sample across the beam.";
    QSignalSpy asked(&instrument, &QtInstrument::handStepRequested);
    QSignalSpy closed(&instrument, &QtInstrument::handStepClosed);
    instrument.begin(hand);
    ASSERT_EQ(asked.count(), 1);
    EXPECT_EQ(asked.first().at(0).toString(), QString("Put the glass sample across the beam."));
    EXPECT_EQ(instrument.poll(reply), Reply::Status::Pending);
    instrument.answerHandStep(false);
    EXPECT_EQ(closed.count(), 1);
    EXPECT_EQ(instrument.poll(reply), Reply::Status::Cancelled);

    // The server goes: Lost, with the reason.
    instrument.setSink(nullptr);
    instrument.begin(collect);
    sim->stop();
    ASSERT_TRUE(ready.wait(15000));
    EXPECT_EQ(instrument.poll(reply), Reply::Status::Lost) << reply.reason;
    EXPECT_FALSE(reply.reason.empty());
}
