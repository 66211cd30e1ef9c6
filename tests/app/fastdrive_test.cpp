// A fast simulated drive (--drive --fast) through the workbench's own lambda-radard: the
// simulator runs faster than the workbench reads, so the server paces to its reader and every
// frame it acquired reaches the map, none lost in transit (issue 13: no frame is skipped for
// mapping). The live map then equals radar-map --recording's map of the same drive, recorded
// by the workbench while it mapped, cell for cell.
#include "mapfeeder.h"
#include "recording.h"
#include "session.h"

#include "framesink.h"
#include "mapinputs.h"
#include "radarserver.h"

#include <QTemporaryDir>

#include "samemap.h"
#include "waitfor.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

using namespace radar;
using namespace radar::workbench;
using radar::test::waitFor;

namespace {

// A reader slower than the simulator for sure, whatever the machine: the GUI thread spends
// this long on every frame (as the plots do under load). 2 ms caps it at 500 frames/s; the
// simulator makes 8,000-27,000 frames/s on an idle machine, and under a parallel build a
// 0.4 ms sink (2,500 frames/s) once kept up with it, so nothing was held back.
class SlowSink : public widgets::FrameSink {
public:
    void setConfiguration(const RadarConfig &, std::uint32_t, const DerivedParams &) override {}
    void pushFrames(const std::vector<Frame> &frames) override
    {
        std::this_thread::sleep_for(std::chrono::microseconds(2000) * frames.size());
    }
};

constexpr std::uint64_t kFrames = 1500; // 6 s of the corridor drive at the module's 250 frames/s

} // namespace

TEST(FastDrive, EveryFrameTheServerAcquiredIsMappedAsRadarMapMapsItsRecording)
{
    QTemporaryDir dir;
    const QString path = dir.filePath("drive.sqlite");
    Session session;
    MapFeeder *feeder = session.enableMap();
    SlowSink slow;
    session.addSink(&slow);
    Options o;
    o.source = Options::Source::BuiltInSim;
    o.scenePath = QStringLiteral(RADAR_SOURCE_DIR "/resources/scenes/corridor-drive.json");
    o.fast = true;
    o.drive = true;
    o.map = true;
    QString error;
    ASSERT_TRUE(session.start(o, error)) << error.toStdString();
    // Recording from before the first frame: the recording holds every frame the map got.
    ASSERT_TRUE(session.recording()->start(path, QStringLiteral("IGEP,Lambda-SIM,test,0"), session.sourceDescription(), error))
        << error.toStdString();
    ASSERT_TRUE(waitFor([&] { return feeder->counters().received >= kFrames; }, 120000)) << feeder->counters().received;
    session.client()->setStreaming(false);
    const server::ServerStats stats = session.serverStats();
    session.recording()->stop();
    session.stop();
    session.removeSink(&slow);
    ASSERT_TRUE(feeder->waitIdle(60000));

    const MapFeeder::Counters c = feeder->counters();
    EXPECT_EQ(session.client()->framesMissed(), 0u) << "no seq gap: no frame was lost between server and map";
    EXPECT_EQ(session.data()->framesMissed(), 0u);
    EXPECT_GT(stats.heldBackForReaders, 0u) << "the simulator ran ahead of the reader and waited for it";
    // Every frame of the drive with a pose is mapped; only those before SIM:DRIV ON have none.
    EXPECT_EQ(c.mapped + c.noPose, c.received);
    EXPECT_EQ(c.rejected, 0u);
    EXPECT_GE(c.mapped, kFrames - 200);

    const mapping::MappingParams params = feeder->effectiveParams();
    auto batch = mapping::makeMapper(feeder->settings().algorithm, params);
    mapapp::InputStats inputs;
    std::string why;
    ASSERT_TRUE(mapapp::mapRecording(path.toStdString(), true, *batch, inputs, why)) << why;
    const mapping::MapSnapshot live = feeder->mapper()->snapshot();
    EXPECT_EQ(live.measurements, c.mapped);
    // The recording holds the frames the map got.
    test::expectSameMap(live, batch->snapshot(), 50);
}

// Without a reader nothing waits: pacing follows readers, never holds acquisition by itself.
TEST(FastDrive, PacingNeedsAReader)
{
    server::ServerOptions so;
    so.port = 0;
    so.quiet = true;
    so.fast = true;
    so.simulatedTime = true;
    so.paceToReaders = true;
    so.backend = "fake";
    server::RadarServer server(so);
    std::string why;
    ASSERT_TRUE(server.start(why)) << why;
    client::RadarClient c;
    c.connectToServer(QStringLiteral("127.0.0.1"), server.port());
    ASSERT_TRUE(waitFor([&] { return c.state() == client::RadarClient::State::Connected; }, 10000));
    c.sendCommand(QStringLiteral("INIT:CONT ON"));
    // No fetch: far more than a ring of frames is acquired meanwhile.
    ASSERT_TRUE(waitFor([&] { return server.stats().acquisitions > 3 * so.ringFrames; }, 60000)) << server.stats().acquisitions;
    EXPECT_EQ(server.stats().heldBackForReaders, 0u);
}
