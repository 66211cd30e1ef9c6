// Server robustness on loopback: slow and stalled clients, dropped queues, abrupt disconnects,
// configuration changes during continuous acquisition, and the sim backend's commands.
#include "testserver.h"

#include "framecodec.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <map>
#include <set>
#include <sys/socket.h>
#include <mutex>
#include <thread>

using namespace radar;
using namespace radar::test;

namespace {

std::string query(client::SyncClient &c, const std::string &line)
{
    std::string answer, error;
    EXPECT_TRUE(c.query(line, answer, error)) << line << ": " << error;
    return answer;
}

void command(client::SyncClient &c, const std::string &line)
{
    std::string error;
    EXPECT_TRUE(c.command(line, error)) << line << ": " << error;
}

Frame fetch(client::SyncClient &c, const std::string &line)
{
    Frame f;
    std::string error;
    EXPECT_TRUE(c.queryFrame(line, f, error)) << line << ": " << error;
    return f;
}

} // namespace

TEST(ServerStress, StalledClientNeverSlowsAcquisitionOrOthers)
{
    TestServer s(fakeOptions(false)); // the module's pace: a reading client keeps up
    auto good = s.connect();
    command(good, "INIT:CONT ON");
    RawConnection stalled(s.srv->port());
    // Thousands of pipelined fetches it never reads: megabytes of answers pile up for it.
    std::string burst;
    for (int i = 0; i < 4000; ++i)
        burst += "FETC:IF? " + std::to_string(i) + "\n";
    stalled.write(burst);
    Frame first = fetch(good, "FETC:IF?");
    std::uint64_t last = first.seq;
    for (int i = 0; i < 60; ++i) {
        Frame f = fetch(good, "FETC:IF? " + std::to_string(last));
        ASSERT_EQ(f.seq, last + 1) << "no gap for the client that keeps up";
        last = f.seq;
    }
    // The stalled one is still served, in order, once it reads.
    std::string payload;
    ASSERT_TRUE(stalled.read(payload));
    Frame f;
    std::string error;
    ASSERT_TRUE(decodeFrame({reinterpret_cast<const std::uint8_t *>(payload.data()), payload.size()}, f, error)) << error;
    EXPECT_GE(f.seq, 1u);
}

TEST(ServerStress, ClientExceedingItsQueueBoundIsDropped)
{
    auto o = fakeOptions(true);
    o.clientQueueBytes = 256 * 1024;
    TestServer s(o);
    auto good = s.connect();
    command(good, "INIT:CONT ON");
    RawConnection hog(s.srv->port());
    // One program message asking for ~1000 frames: more than its bound in one go.
    std::string msg = "FETC:IF?";
    for (int i = 0; i < 1000; ++i)
        msg += ";FETC:IF?";
    hog.write(msg + "\n");
    EXPECT_TRUE(hog.closedByPeer(10000)) << "the server drops the connection whose queue overflows";
    EXPECT_NE(query(good, "*IDN?").find("Lambda-"), std::string::npos);
    Frame f = fetch(good, "FETC:IF?");
    EXPECT_EQ(f.ifCodes.size(), 288u);
}

TEST(ServerStress, AbruptDisconnectsWithPendingWork)
{
    TestServer s;
    auto good = s.connect();
    for (int i = 0; i < 30; ++i) {
        RawConnection r(s.srv->port());
        switch (i % 3) {
        case 0: r.write("FETC:IF? 99999999\n"); break;              // waiting for a frame
        case 1: r.write("MEAS:IF?;MEAS:SPEC?;*IDN?\nCONF:ALL"); break; // partial message
        case 2: r.write("PTU:PAN 90;*OPC?\n"); break;                // waiting for motion
        }
        if (i % 2)
            r.abortWithReset();
    }
    EXPECT_NE(query(good, "*IDN?").find("Lambda-"), std::string::npos);
    EXPECT_EQ(fetch(good, "MEAS:IF?").ifCodes.size(), 288u);
}

TEST(ServerStress, HalfClosedClientStillGetsItsAnswers)
{
    TestServer s;
    RawConnection r(s.srv->port());
    r.write("MEAS:TARG?;*IDN?\n");
    ::shutdown(r.fd(), SHUT_WR); // as `nc -N` does after its input
    std::string line;
    ASSERT_TRUE(r.read(line));
    EXPECT_NE(line.find("\"targets\""), std::string::npos) << line;
    ASSERT_TRUE(r.read(line));
    EXPECT_NE(line.find("Lambda-"), std::string::npos);
    EXPECT_TRUE(r.closedByPeer(5000));
}

TEST(ServerStress, ConfigChangesDuringContinuousAcquisitionNeverMixInAFrame)
{
    TestServer s(fakeOptions(true));
    auto changer = s.connect();
    auto reader = s.connect();
    std::mutex mutex;
    std::map<std::uint32_t, std::size_t> samplesOfId;
    samplesOfId[static_cast<std::uint32_t>(nlohmann::json::parse(query(changer, "CONF:ALL?"))["config_id"])] = 288;
    command(changer, "INIT:CONT ON");
    std::atomic<bool> done{false};
    std::atomic<std::uint32_t> finalId{0};
    std::thread t([&] {
        const int sizes[] = {256, 288, 200, 512};
        for (int i = 0; i < 40; ++i) {
            int n = sizes[i % 4];
            command(changer, "CONF:ADC:SAMP " + std::to_string(n));
            auto j = nlohmann::json::parse(query(changer, "CONF:ALL?"));
            std::lock_guard lock(mutex);
            samplesOfId[j["config_id"].get<std::uint32_t>()] = static_cast<std::size_t>(j["samples"].get<int>());
            finalId = j["config_id"].get<std::uint32_t>();
            // Let some frames of this configuration be acquired before the next change.
            Frame f = fetch(changer, "FETC:IF?");
            while (f.configId < finalId && f.seq > 0)
                f = fetch(changer, "FETC:IF? " + std::to_string(f.seq));
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
        done = true;
    });
    std::uint64_t last = fetch(reader, "FETC:IF?").seq;
    std::size_t checked = 0;
    std::set<std::uint32_t> ids;
    std::vector<std::pair<std::uint32_t, std::size_t>> seen;
    // Pipelined fetches, 8 in flight, as a streaming client does.
    std::string error;
    for (int k = 0; k < 8; ++k)
        ASSERT_TRUE(reader.sendLine("FETC:IF? " + std::to_string(last + static_cast<std::uint64_t>(k)), error));
    std::uint64_t nextAfter = last + 8;
    // Until the reader has seen a frame of the last configuration.
    while (!done || last == 0 || ids.empty() || *ids.rbegin() < finalId) {
        std::string payload;
        bool block = false;
        ASSERT_TRUE(reader.readResponse(payload, block, error)) << error;
        ASSERT_TRUE(block);
        Frame f;
        ASSERT_TRUE(decodeFrame({reinterpret_cast<const std::uint8_t *>(payload.data()), payload.size()}, f, error)) << error;
        if (f.seq > last) {
            last = f.seq;
            nextAfter = std::max(nextAfter, last); // behind the ring: continue from what came
        }
        ASSERT_TRUE(reader.sendLine("FETC:IF? " + std::to_string(nextAfter++), error));
        if (f.seq != last)
            continue;
        seen.emplace_back(f.configId, f.ifCodes.size());
        ids.insert(f.configId);
        if (seen.size() > 200000)
            break;
    }
    t.join();
    for (auto [id, count] : seen) {
        auto it = samplesOfId.find(id);
        ASSERT_NE(it, samplesOfId.end()) << "frame of unknown config " << id;
        EXPECT_EQ(count, it->second) << "frame of config " << id;
        ++checked;
    }
    EXPECT_GE(ids.size(), 10u) << "frames of many configurations were checked";
    EXPECT_GT(checked, 100u);
    for (int k = 0; k < 8; ++k) {
        std::string payload;
        bool block = false;
        reader.readResponse(payload, block, error);
    }
}

TEST(ServerStress, RingHoldsAtLeast1024FramesForLateFetches)
{
    auto o = fakeOptions(true);
    o.ringFrames = 1024;
    TestServer s(o);
    auto c = s.connect();
    Frame first = fetch(c, "MEAS:IF?");
    command(c, "INIT:CONT ON");
    Frame now = fetch(c, "FETC:IF?");
    while (now.seq < first.seq + 1100)
        now = fetch(c, "FETC:IF? " + std::to_string(now.seq));
    command(c, "INIT:CONT OFF");
    now = fetch(c, "MEAS:IF?"); // with continuous acquisition off, this is the newest frame for good
    Frame old = fetch(c, "FETC:IF? " + std::to_string(now.seq - 1024));
    EXPECT_EQ(old.seq, now.seq - 1023) << "a frame 1023 acquisitions back is still held";
    Frame older = fetch(c, "FETC:IF? " + std::to_string(now.seq - 1030));
    EXPECT_EQ(older.seq, now.seq - 1023) << "the ring holds exactly 1024: older ones are gone";
    Frame oldest = fetch(c, "FETC:IF? 0");
    EXPECT_GT(oldest.seq, first.seq) << "the oldest ones left the ring: the gap shows in seq";
}

// The sim backend with the project's simulator (or its closed-form fallback).
TEST(SimBackend, SceneCommandsAndDeterministicSeed)
{
    server::ServerOptions o;
    o.backend = "sim";
    o.fast = true;
    TestServer s(o);
    auto c = s.connect();
    EXPECT_NE(query(c, "*IDN?").find(",Lambda-SIM,"), std::string::npos);
    std::string scene = R"({"format":"radar-scene/1","name":"driver-test","seed":5,)"
                        R"("reflectors":[{"position":[4.0,0.0,1.3],"rcs_dbsm":10.0}]})";
    command(c, "SIM:SCEN #" + std::to_string(std::to_string(scene.size()).size()) + std::to_string(scene.size()) + scene);
    EXPECT_EQ(query(c, "SIM:SCEN?"), "driver-test");
    std::string error;
    EXPECT_FALSE(c.command("SIM:SCEN \"{\"\"name\"\": 3}\"", error));
    EXPECT_EQ(errorCode(error), -224) << error;
    EXPECT_EQ(query(c, "SIM:SCEN?"), "driver-test") << "a bad scene changes nothing";
    command(c, "SIM:SEED 42");
    Frame a = fetch(c, "MEAS:IF?");
    command(c, "SIM:SEED 42");
    Frame b = fetch(c, "MEAS:IF?");
    EXPECT_EQ(a.ifCodes, b.ifCodes) << "same seed, scene and commands give the same frames";
    auto targets = nlohmann::json::parse(query(c, "MEAS:TARG?"));
    ASSERT_GE(targets["targets"].size(), 1u);
    EXPECT_NEAR(targets["targets"][0]["range_m"].get<double>(), 4.0, 0.3);
    EXPECT_FALSE(c.command("SIM:SAMP unobtainium", error));
    EXPECT_EQ(errorCode(error), -224);
    command(c, "SIM:SAMP NONE");
    command(c, "SIM:SENS 0,0,1.3,0");
    EXPECT_EQ(query(c, "SIM:DRIV?"), "0");
}

TEST(SimBackend, DriveFollowsTheTrajectoryAndStampsItsPose)
{
    server::ServerOptions o;
    o.backend = "sim";
    o.scenePath = std::string(RADAR_SOURCE_DIR) + "/resources/scenes/corridor-drive.json";
    o.fast = true;
    TestServer s(o);
    ASSERT_TRUE(s.started);
    auto c = s.connect();
    EXPECT_EQ(query(c, "SIM:SCEN?"), "corridor-drive");
    Frame still = fetch(c, "MEAS:IF?");
    EXPECT_FALSE(still.pose.known()) << "no POSE and no drive: unknown";
    command(c, "SIM:DRIV ON");
    EXPECT_EQ(query(c, "SIM:DRIV?"), "1");
    Frame a = fetch(c, "MEAS:IF?");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    Frame b = fetch(c, "MEAS:IF?");
    ASSERT_TRUE(a.pose.known());
    // The corridor drive goes from x = 1 to x = 26 m along y = 1.25 in 50 s (0.5 m/s).
    EXPECT_NEAR(a.pose.y, 1.25f, 1e-3f);
    EXPECT_GE(a.pose.x, 1.0f);
    EXPECT_GT(b.pose.x, a.pose.x) << "the pose follows the drive in real time";
    EXPECT_NEAR(b.pose.x - a.pose.x, 0.5 * static_cast<double>(b.tNs - a.tNs) * 1e-9, 0.05);
    command(c, "SIM:DRIV OFF");
    EXPECT_EQ(query(c, "SIM:DRIV?"), "0");
}
