// The server under load from one connection: a 4 MiB scene, a slow simulator capture, a client
// that pipelines thousands of fetches without reading, and big frames in the ring. None of them
// may freeze the network thread, make it wait for the simulator, or grow memory without bound.
#include "testserver.h"

#include "framecodec.h"
#include "framering.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include <sys/socket.h>

using namespace radar;
using namespace radar::test;

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::string block(const std::string &payload)
{
    std::string len = std::to_string(payload.size());
    return "#" + std::to_string(len.size()) + len + payload;
}

// A valid scene of about `bytes` bytes, most of it a trajectory of waypoints; `breakLast` makes
// the last waypoint's time go backwards, which the parser finds only at the very end.
std::string bigScene(std::size_t bytes, bool breakLast)
{
    std::string s = R"({"format":"radar-scene/1","name":"big-scene","seed":3,)"
                    R"("reflectors":[{"position":[4.0,0.0,1.3],"rcs_dbsm":10.0}],)"
                    R"("trajectory":{"waypoints":[)";
    char buf[128];
    int i = 0;
    while (s.size() + 128 < bytes) {
        std::snprintf(buf, sizeof buf, R"(%s{"t":%d.5,"x":%d.25,"y":1.25,"heading_deg":0.0})", i ? "," : "", i, i % 1000);
        s += buf;
        ++i;
    }
    std::snprintf(buf, sizeof buf, R"(,{"t":%d.5,"x":0.0,"y":1.25,"heading_deg":0.0})", breakLast ? 0 : i);
    s += buf;
    s += "]}}";
    return s;
}

// The n-th worst of the samples (1 = the worst): one scheduler hiccup on a busy 2-core machine
// is not the server's doing, a parse on the network thread shows in every sample it overlaps.
double nthWorst(std::vector<double> v, std::size_t n)
{
    std::sort(v.begin(), v.end(), std::greater<>());
    return v.size() >= n ? v[n - 1] : 0.0;
}

// Another client's view: *IDN? round trips, every few ms, until told to stop.
class LatencyProbe {
public:
    LatencyProbe(const TestServer &s, std::string query = "*IDN?") : m_client(s.connect()), m_query(std::move(query))
    {
        m_thread = std::thread([this] { run(); });
    }
    ~LatencyProbe() { stop(); }
    std::vector<double> stop()
    {
        m_stop = true;
        if (m_thread.joinable())
            m_thread.join();
        return m_samples;
    }
    bool failed() const { return m_failed; }

private:
    void run()
    {
        while (!m_stop) {
            std::string answer, error;
            auto t0 = Clock::now();
            if (!m_client.query(m_query, answer, error)) {
                m_failed = true;
                return;
            }
            m_samples.push_back(msSince(t0));
            std::this_thread::sleep_for(std::chrono::milliseconds(3));
        }
    }
    client::SyncClient m_client;
    std::string m_query;
    std::atomic<bool> m_stop{false};
    std::atomic<bool> m_failed{false};
    std::vector<double> m_samples;
    std::thread m_thread;
};

server::ServerOptions simOptions()
{
    server::ServerOptions o;
    o.backend = "sim";
    o.fast = true;
    return o;
}

// A command whose line may be megabytes: a failure names only its start.
void bigCommand(client::SyncClient &c, const std::string &line)
{
    std::string error;
    EXPECT_TRUE(c.command(line, error)) << line.substr(0, 60) << "...: " << error.substr(0, 300);
}

} // namespace

// protocol.md: other clients are answered within 50 ms while one sends a 4 MiB scene; the scene
// is parsed off the network thread, its connection's answers and errors stay in order.
TEST(ServerLoad, FourMebibyteSceneNeverHoldsUpOtherClients)
{
    TestServer s(simOptions());
    const std::string good = bigScene(4000 * 1024, false);
    const std::string bad = bigScene(4000 * 1024, true);
    ASSERT_LT(good.size() + 32, std::size_t(4) << 20) << "within SIM:SCEN's 4 MiB";
    RawConnection sender(s.srv->port());
    ASSERT_TRUE(sender.ok());
    std::string line;
    LatencyProbe probe(s);
    std::this_thread::sleep_for(std::chrono::milliseconds(100)); // the probe's samples before, too
    // All at once: the valid scene, then how it went.
    auto t0 = Clock::now();
    sender.write("SIM:SCEN " + block(good) + "\nSYST:ERR?;SIM:SCEN?\n");
    ASSERT_TRUE(sender.read(line, 30000));
    EXPECT_EQ(line, "0,\"No error\"");
    ASSERT_TRUE(sender.read(line, 30000));
    EXPECT_EQ(line, "big-scene");
    double goodMs = msSince(t0);
    // Slowly, in 64 KiB pieces: the invalid one, refused with -224 and its JSON path.
    std::string message = "SIM:SCEN " + block(bad) + "\nSYST:ERR?;SIM:SCEN?\n";
    for (std::size_t off = 0; off < message.size(); off += 64 * 1024) {
        sender.write(message.substr(off, 64 * 1024));
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    ASSERT_TRUE(sender.read(line, 30000));
    EXPECT_EQ(errorCode(line), -224) << line.substr(0, 300);
    EXPECT_NE(line.find("trajectory.waypoints["), std::string::npos) << line.substr(0, 300);
    ASSERT_TRUE(sender.read(line, 30000));
    EXPECT_EQ(line, "big-scene") << "a bad scene changes nothing";
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::vector<double> samples = probe.stop();
    ASSERT_FALSE(probe.failed());
    ASSERT_GE(samples.size(), 20u);
    std::printf("scene of %zu bytes answered in %.0f ms; *IDN? worst %.1f ms, 2nd worst %.1f ms of %zu\n", good.size(), goodMs,
                nthWorst(samples, 1), nthWorst(samples, 2), samples.size());
    EXPECT_LT(nthWorst(samples, 2), 50.0) << "other clients are answered within 50 ms";
}

// The connection that sent a scene waits for it: later units see it applied, its error comes in
// order, and *OPC? answers after it.
TEST(ServerLoad, SceneErrorsAndAnswersStayInOrder)
{
    TestServer s(simOptions());
    RawConnection r(s.srv->port());
    std::string badScene = R"({"format":"radar-scene/1","name":"x","reflectors":[{"position":[1.0,2.0]}]})";
    std::string goodScene = R"({"format":"radar-scene/1","name":"in-order"})";
    r.write("SIM:SCEN " + block(badScene) + ";*OPC?;SYST:ERR?;SIM:SCEN " + block(goodScene) + ";SIM:SCEN?;*OPC?;SYST:ERR?\n");
    std::string line;
    ASSERT_TRUE(r.read(line));
    EXPECT_EQ(line, "1");
    ASSERT_TRUE(r.read(line));
    EXPECT_EQ(errorCode(line), -224) << line;
    EXPECT_NE(line.find("reflectors[0].position"), std::string::npos) << line;
    ASSERT_TRUE(r.read(line));
    EXPECT_EQ(line, "in-order");
    ASSERT_TRUE(r.read(line));
    EXPECT_EQ(line, "1");
    ASSERT_TRUE(r.read(line));
    EXPECT_EQ(line, "0,\"No error\"");
    // A number too large for the parser is a refused scene, not a dead server.
    r.write("SIM:SCEN " + block(R"({"format":"radar-scene/1","name":"huge","seed":1e400})") + ";SYST:ERR?;SIM:SCEN?\n");
    ASSERT_TRUE(r.read(line));
    EXPECT_EQ(errorCode(line), -224) << line;
    ASSERT_TRUE(r.read(line));
    EXPECT_EQ(line, "in-order");
}

// CONF:ALL's JSON errors are -224 naming what was wrong; nothing changes.
TEST(ServerLoad, ConfAllJsonErrorsAnswer224)
{
    TestServer s;
    auto c = s.connect();
    std::string before = q(c, "CONF:ALL?");
    for (const char *json : {R"({"samples":)", R"({"samples":1e400})", R"([1,2])"}) {
        std::string error;
        EXPECT_FALSE(c.command(std::string("CONF:ALL ") + block(json), error)) << json;
        EXPECT_EQ(errorCode(error), -224) << json << ": " << error;
    }
    EXPECT_EQ(q(c, "CONF:ALL?"), before);
}

namespace {

// A scene whose every capture is slow (some 300 ms on a 2-core test machine): 1000 reflectors
// behind 250 walls, each path checked against each wall.
std::string slowScene()
{
    std::string s = R"({"format":"radar-scene/1","name":"slow-scene","walls":[)";
    char buf[160];
    for (int i = 0; i < 250; ++i) {
        double x = 3.0 + 0.01 * i;
        std::snprintf(buf, sizeof buf, R"(%s{"from":[%.2f,-4.0],"to":[%.2f,4.0],"material":"brick"})", i ? "," : "", x, x + 0.3);
        s += buf;
    }
    s += R"(],"reflectors":[)";
    for (int i = 0; i < 1000; ++i) {
        std::snprintf(buf, sizeof buf, R"(%s{"position":[%.3f,%.3f,1.3],"rcs_dbsm":0.0})", i ? "," : "", 2.0 + 0.02 * i, -1.0 + 0.002 * i);
        s += buf;
    }
    return s + "]}";
}

double bestOf(int n, const std::function<double()> &measure)
{
    double best = 1e300;
    for (int i = 0; i < n; ++i)
        best = std::min(best, measure());
    return best;
}

} // namespace

// The network thread never waits for the simulator: with captures taking long, the SIMulation
// queries and commands answer in a small part of one capture.
TEST(ServerLoad, SimCommandsNeverWaitForASlowCapture)
{
    TestServer s(simOptions());
    auto c = s.connect();
    bigCommand(c, "SIM:SCEN " + block(slowScene()));
    frame(c, "MEAS:IF?"); // the first capture of a scene also calibrates: not measured
    double captureMs = bestOf(3, [&] {
        auto t0 = Clock::now();
        frame(c, "MEAS:IF?");
        return msSince(t0);
    });
    double idleMs = bestOf(5, [&] {
        auto t0 = Clock::now();
        q(c, "*IDN?");
        return msSince(t0);
    });
    std::printf("one capture %.1f ms, an idle round trip %.2f ms\n", captureMs, idleMs);
    ASSERT_GT(captureMs, 20 * idleMs) << "the scene makes captures slow enough to tell waiting from not";
    cmd(c, "INIT:CONT ON"); // captures back to back from now on
    auto other = s.connect();
    std::vector<double> samples;
    for (int i = 0; i < 12; ++i) {
        for (const char *line : {"SIM:SCEN?", "SIM:DRIV?", "*IDN?"}) {
            auto t0 = Clock::now();
            q(other, line);
            samples.push_back(msSince(t0));
        }
        for (const char *line : {"SIM:SENS 0,0,1.3,0", "SIM:SAMP NONE", "SIM:SEED 7", "SIM:DRIV OFF"}) {
            auto t0 = Clock::now();
            cmd(other, line); // with ;:SYST:ERR? behind it: its answer means it ran
            samples.push_back(msSince(t0));
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(7)); // land at varying points of a capture
    }
    cmd(c, "INIT:CONT OFF");
    std::printf("SIM:* during captures: worst %.1f ms, 2nd worst %.1f ms of %zu\n", nthWorst(samples, 1), nthWorst(samples, 2),
                samples.size());
    EXPECT_LT(nthWorst(samples, 2), captureMs / 4) << "a command that waits for the capture takes half of one on average";
}

// The output cap holds while a connection's answers are produced: 10,000 pipelined fetches that
// are never read queue at most the cap and one answer, and every answer comes, in order, later.
TEST(ServerLoad, OutputCapHoldsWhileAnswersAreProduced)
{
    TestServer s;
    auto c = s.connect();
    const std::size_t answerBytes = frame(c, "MEAS:IF?").ifCodes.size() * 2 + 64 + 16; // a block and its header
    RawConnection hog(s.srv->port());
    const int total = 10000;
    std::string burst;
    for (int i = 0; i < total; ++i)
        burst += i % 10 == 9 ? "*IDN?\n" : "FETC:IF? 0\n";
    std::thread writer([&] { hog.write(burst); }); // may block while the server stops reading
    // Until the queue stops growing (bounded: a few seconds at most).
    std::size_t last = SIZE_MAX;
    for (int i = 0; i < 50; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        std::size_t now = s.srv->stats().queuedOutputBytes;
        if (now == last && now > 0)
            break;
        last = now;
    }
    server::ServerStats st = s.srv->stats();
    std::printf("queued %zu bytes, peak %zu, cap %zu\n", st.queuedOutputBytes, st.peakOutputBytes, st.outputCapBytes);
    EXPECT_GT(st.queuedOutputBytes, 0u);
    EXPECT_LE(st.peakOutputBytes, st.outputCapBytes + answerBytes) << "at most the cap and one answer";
    EXPECT_NE(q(c, "*IDN?").find("Lambda-FAKE"), std::string::npos) << "others are served meanwhile";
    for (int i = 0; i < total; ++i) {
        std::string answer;
        ASSERT_TRUE(hog.read(answer, 10000)) << "answer " << i;
        if (i % 10 == 9) {
            ASSERT_NE(answer.find("Lambda-FAKE"), std::string::npos) << "answer " << i;
        } else {
            Frame f;
            std::string error;
            ASSERT_TRUE(decodeFrame({reinterpret_cast<const std::uint8_t *>(answer.data()), answer.size()}, f, error)) << i << ": " << error;
        }
    }
    writer.join();
    EXPECT_LE(s.srv->stats().peakOutputBytes, st.outputCapBytes + answerBytes);
}

// A client that never reads cannot hold more than the cap, nor its slot for ever.
TEST(ServerLoad, ClientThatNeverReadsIsDroppedAfterItsTimeout)
{
    auto o = fakeOptions();
    o.stalledClientTimeoutS = 1.0;
    TestServer s(o);
    auto c = s.connect();
    frame(c, "MEAS:IF?");
    RawConnection hog(s.srv->port());
    std::string burst;
    for (int i = 0; i < 10000; ++i)
        burst += "FETC:IF? 0\n";
    std::thread writer([&] { hog.write(burst); });
    bool dropped = false;
    for (int i = 0; i < 150 && !dropped; ++i) { // 15 s at most
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        dropped = s.srv->stats().connections == 1;
    }
    EXPECT_TRUE(dropped) << "the server closes the connection that read nothing for its timeout";
    ::shutdown(hog.fd(), SHUT_RDWR); // ends the writer if it still waits
    writer.join();
    EXPECT_NE(q(c, "*IDN?").find("Lambda-FAKE"), std::string::npos);
}

// The ring is bounded in bytes too; the oldest leave first, so the frames held are always the
// most recent ones, consecutive, and a reader that keeps up loses none.
TEST(ServerLoad, RingIsBoundedInBytesAndKeepsTheNewest)
{
    auto o = fakeOptions(false); // the module's pace
    o.ringBytes = 2u << 20;
    TestServer s(o);
    auto c = s.connect();
    cmd(c, "CONF:ADC:DIV 4");
    cmd(c, "CONF:ADC:SAMP 4096");
    cmd(c, "CONF:PROC:PAD 4");
    Frame f = frame(c, "MEAS:SPEC?");
    const std::size_t entryBytes = 4096 * 2 + f.spectrumDb.size() * 4 + 2 * 64;
    ASSERT_GT(entryBytes * 100, o.ringBytes) << "fewer than 100 of these fit";
    cmd(c, "INIT:CONT ON");
    std::uint64_t last = frame(c, "FETC:IF?").seq;
    std::string error;
    for (int k = 1; k <= 8; ++k) // pipelined, 8 in flight, as a streaming client does
        ASSERT_TRUE(c.sendLine("FETC:IF? " + std::to_string(last + static_cast<std::uint64_t>(k) - 1), error));
    std::uint64_t next = last + 8;
    int gaps = 0;
    for (int i = 0; i < 100; ++i) {
        std::string payload;
        bool isBlock = false;
        ASSERT_TRUE(c.readResponse(payload, isBlock, error)) << error;
        Frame g;
        ASSERT_TRUE(decodeFrame({reinterpret_cast<const std::uint8_t *>(payload.data()), payload.size()}, g, error)) << error;
        gaps += g.seq != last + 1;
        last = g.seq;
        ASSERT_TRUE(c.sendLine("FETC:IF? " + std::to_string(next++), error));
    }
    for (int k = 0; k < 8; ++k) {
        std::string payload;
        bool isBlock = false;
        c.readResponse(payload, isBlock, error);
    }
    EXPECT_EQ(gaps, 0) << "a reader that keeps up loses nothing";
    cmd(c, "INIT:CONT OFF");
    Frame newest = frame(c, "MEAS:IF?"); // the newest for good
    server::ServerStats st = s.srv->stats();
    std::printf("ring: %zu frames, %zu bytes of %zu\n", st.ringFrames, st.ringBytes, o.ringBytes);
    EXPECT_LE(st.ringBytes, o.ringBytes);
    EXPECT_GE(st.ringBytes + 2 * entryBytes, o.ringBytes) << "the budget is used, not a count far below it";
    Frame oldest = frame(c, "FETC:IF? 0");
    EXPECT_EQ(oldest.seq, newest.seq - st.ringFrames + 1) << "what is held is the newest, without a hole";
}

// The ring's eviction itself: oldest first until the bytes fit, never the newest.
TEST(ServerLoad, RingEvictsOldestFirstAndAlwaysKeepsTheNewest)
{
    server::FrameRing ring(100, 10000);
    auto entry = [](std::uint64_t seq, std::size_t bytes) {
        server::RingEntry e;
        e.seq = seq;
        e.ifBlock = std::make_shared<const std::string>(bytes, 'x');
        return e;
    };
    for (std::uint64_t seq = 1; seq <= 30; ++seq)
        ring.push(entry(seq, 1000));
    EXPECT_EQ(ring.size(), 10u);
    EXPECT_EQ(ring.bytes(), 10000u);
    server::RingEntry e;
    ASSERT_TRUE(ring.after(0, e));
    EXPECT_EQ(e.seq, 21u) << "the oldest went first";
    ring.push(entry(31, 25000)); // alone larger than the budget
    EXPECT_EQ(ring.size(), 1u);
    ASSERT_TRUE(ring.newest(e));
    EXPECT_EQ(e.seq, 31u);
    ring.push(entry(32, 10));
    EXPECT_EQ(ring.size(), 1u) << "the big one leaves as soon as a newer one is there";
    EXPECT_EQ(ring.bytes(), 10u);
}
