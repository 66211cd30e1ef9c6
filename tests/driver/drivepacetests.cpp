// A fast drive paced to its readers (lambda-radard --fast --pace-to-readers, the workbench's
// --fast): the simulator runs far faster than a reader fetching one frame at a time, yet the
// reader gets every frame, seq after seq, and the server says it held acquisition back for
// it. Without the pacing the same reader falls off the ring (the protocol's gap); and a
// reader that stops fetching holds acquisition back for at most AcquisitionEngine's 3 s.
#include "testserver.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

using namespace radar;
using radar::test::TestServer;

namespace {

server::ServerOptions paced(bool pace)
{
    server::ServerOptions o;
    o.backend = "fake";
    o.fast = true;
    o.simulatedTime = true;
    o.paceToReaders = pace;
    o.ringFrames = 64; // a short ring: a slow reader falls off it quickly without pacing
    return o;
}

// Fetches `count` frames one after the other (no pipelining), a little slower than the
// fast server acquires; returns the frames missed (seq gaps).
std::uint64_t readSlowly(client::SyncClient &c, int count)
{
    std::string error;
    EXPECT_TRUE(c.command("INIT:CONT ON", error)) << error;
    Frame f;
    EXPECT_TRUE(c.queryFrame("FETC:IF?", f, error)) << error;
    std::uint64_t last = f.seq, missed = 0;
    for (int i = 0; i < count; ++i) {
        if (!c.queryFrame("FETC:IF? " + std::to_string(last), f, error)) {
            ADD_FAILURE() << error;
            break;
        }
        missed += f.seq - last - 1;
        last = f.seq;
        std::this_thread::sleep_for(std::chrono::microseconds(300));
    }
    return missed;
}

} // namespace

TEST(DrivePacing, AReaderSlowerThanTheSimulatorGetsEveryFrame)
{
    TestServer server(paced(true));
    ASSERT_TRUE(server.started);
    auto c = server.connect();
    EXPECT_EQ(readSlowly(c, 600), 0u);
    EXPECT_GT(server.srv->stats().heldBackForReaders, 0u) << "the server was faster and waited for the reader";
}

TEST(DrivePacing, WithoutPacingTheSameReaderSeesGaps)
{
    TestServer server(paced(false));
    ASSERT_TRUE(server.started);
    auto c = server.connect();
    EXPECT_GT(readSlowly(c, 600), 0u) << "the reader falls behind a 64-frame ring";
    EXPECT_EQ(server.srv->stats().heldBackForReaders, 0u);
}

TEST(DrivePacing, AReaderThatStopsHoldsAcquisitionBackBriefly)
{
    TestServer server(paced(true));
    ASSERT_TRUE(server.started);
    auto c = server.connect();
    EXPECT_EQ(readSlowly(c, 50), 0u);
    const std::uint64_t before = server.srv->stats().acquisitions;
    // The reader stops. After its 3 s acquisition runs on by itself: far more than the ring.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (server.srv->stats().acquisitions < before + 10 * 64 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    EXPECT_GE(server.srv->stats().acquisitions, before + 10 * 64);
}

TEST(DrivePacing, NeedsSimulatedTime)
{
    // At the module's pace (real time) a reader never slows acquisition (protocol.md).
    server::ServerOptions o = paced(true);
    o.simulatedTime = false;
    TestServer server(o);
    ASSERT_TRUE(server.started);
    auto c = server.connect();
    EXPECT_GT(readSlowly(c, 600), 0u);
    EXPECT_EQ(server.srv->stats().heldBackForReaders, 0u);
}
