// The soak of issue 11: a real lambda-radard (--backend sim --fast), 16 clients of every kind
// (keeping up, slow, vanishing mid-stream, polling, changing the configuration), and radar-record,
// for RADAR_SOAK_SECONDS (40 s in ctest; scripts/soak.sh runs 600). Asserts that the server's
// resident memory is flat after warm-up (< 5 % growth), that no frame is lost to a reader that
// keeps up, that the recorder misses nothing, and that the server is alive and answering at the end.

#include "childprocess.h"
#include "radarserver.h"
#include "soakclient.h"
#include "syncclient.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <regex>
#include <unistd.h>
#include <vector>

namespace radar::soak {
namespace {

using Clock = std::chrono::steady_clock;

struct Sample {
    double tS = 0;
    long rssKib = 0;
    std::uint64_t seq = 0; // newest frame the server held
};

// RADAR_SOAK_SECONDS, at least 20 so warm-up and the end stay apart; 40 when unset.
bool soakSeconds(double &seconds, std::string &error)
{
    const char *text = std::getenv("RADAR_SOAK_SECONDS");
    seconds = 40;
    if (!text)
        return true;
    char *end = nullptr;
    seconds = std::strtod(text, &end);
    if (end == text || *end != '\0' || !(seconds >= 20 && seconds <= 86400)) {
        error = std::string("RADAR_SOAK_SECONDS must be a number of seconds from 20 to 86400, got \"") + text + "\"";
        return false;
    }
    return true;
}

long maxRss(const std::vector<Sample> &samples, double fromS, double toS)
{
    long best = -1;
    for (const auto &s : samples)
        if (s.tS >= fromS && s.tS <= toS)
            best = std::max(best, s.rssKib);
    return best;
}

// The first time the server had made `frames` frames since the first sample; -1 if never.
double timeOfFrames(const std::vector<Sample> &samples, std::uint64_t frames)
{
    for (const auto &s : samples)
        if (s.seq >= samples.front().seq + frames)
            return s.tS;
    return -1;
}

// A scene of 200 corner reflectors behind 20 glass walls: it makes each simulated acquisition
// cost enough that --fast gives some 2000 frames/s on a free core (12000 with the default scene),
// a rate the readers can follow on a busy 2-core machine and the recorder can store.
// A number of tenths as JSON text ("-4.3"), without the locale that std::to_string(double) uses.
std::string tenths(int t)
{
    std::string s = t < 0 ? "-" : "";
    s += std::to_string(std::abs(t) / 10);
    s += '.';
    s += std::to_string(std::abs(t) % 10);
    return s;
}

std::string heavyScene()
{
    std::string scene = R"({"format":"radar-scene/1","name":"soak","seed":5,"reflectors":[)";
    for (int i = 0; i < 200; ++i) {
        scene += i ? ",{\"position\":[" : "{\"position\":[";
        scene += tenths(30 + (i % 20) * 5);
        scene += ',';
        scene += tenths(-50 + (i / 20) * 7);
        scene += ",1.0],\"rcs_dbsm\":-10}";
    }
    scene += R"(],"walls":[)";
    for (int i = 0; i < 20; ++i) {
        const std::string x = std::to_string(2 + i);
        scene += i ? ",{\"from\":[" : "{\"from\":[";
        scene += x;
        scene += ",-8],\"to\":[";
        scene += x;
        scene += ",8],\"material\":\"glass\",\"height\":[0,3]}";
    }
    scene += "]}";
    return scene;
}

std::vector<std::unique_ptr<SoakClient>> makeClients(const std::string &address)
{
    std::vector<std::unique_ptr<SoakClient>> clients;
    const std::pair<ClientRole, int> mix[] = {
        {ClientRole::KeepUp, 6}, {ClientRole::Slow, 4}, {ClientRole::Vanishing, 4},
        {ClientRole::Poller, 1}, {ClientRole::Configurer, 1}};
    for (const auto &[role, count] : mix)
        for (int i = 0; i < count; ++i)
            clients.push_back(std::make_unique<SoakClient>(address, role, i));
    return clients;
}

class Soak : public ::testing::Test {
protected:
    void SetUp() override
    {
        m_dir = std::filesystem::temp_directory_path() / ("radar-soak-" + std::to_string(::getpid()));
        std::filesystem::create_directories(m_dir);
    }
    void TearDown() override
    {
        if (!HasFailure())
            std::filesystem::remove_all(m_dir);
        else
            std::printf("soak: logs kept in %s\n", m_dir.c_str());
    }
    bool startServer(std::string &address, std::string &error)
    {
        if (!m_server.start({std::string(RADAR_BINARY_DIR) + "/bin/lambda-radard", "--backend", "sim", "--fast", "--listen", "127.0.0.1:0"},
                            (m_dir / "server.log").string(), error))
            return false;
        std::string line;
        std::smatch m;
        static const std::regex listening("listening on (127\\.0\\.0\\.1:[0-9]+)");
        if (!m_server.readLine(line, 30000) || !std::regex_search(line, m, listening)) {
            error = "lambda-radard did not say where it listens: \"" + line + "\"";
            return false;
        }
        address = m[1];
        return true;
    }
    std::filesystem::path m_dir;
    ChildProcess m_server;
};

TEST_F(Soak, ServerMemoryFlatNoFrameLostRecorderMissesNothing)
{
    double seconds = 0;
    std::string error, address;
    ASSERT_TRUE(soakSeconds(seconds, error)) << error;
    ASSERT_TRUE(startServer(address, error)) << error;
    client::SyncClient control;
    ASSERT_TRUE(control.connect(address, 5000, error)) << error;
    ASSERT_TRUE(control.command("SIM:SCEN " + scpiBlock(heavyScene()), error)) << error;
    ASSERT_TRUE(control.command("INIT:CONT ON", error)) << error;

    const auto start = Clock::now();
    const auto until = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    ChildProcess recorder;
    const std::string recordSeconds = std::to_string(static_cast<int>(seconds) - 5);
    ASSERT_TRUE(recorder.start({std::string(RADAR_BINARY_DIR) + "/bin/radar-record", "--connect", address, "--out",
                                (m_dir / "soak.rlr").string(), "--seconds", recordSeconds},
                               (m_dir / "record.log").string(), error)) << error;
    auto clients = makeClients(address);
    for (auto &c : clients)
        c->start(until);

    // Resident memory and the newest seq, four times a second, while the server lives.
    std::vector<Sample> samples;
    while (Clock::now() < until && m_server.running()) {
        Sample s;
        s.tS = std::chrono::duration<double>(Clock::now() - start).count();
        s.rssKib = m_server.residentKib();
        Frame newest;
        if (control.queryFrame("FETC:IF?", newest, error))
            s.seq = newest.seq;
        samples.push_back(s);
        std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
    for (auto &c : clients)
        c->join();
    ASSERT_TRUE(m_server.running()) << "lambda-radard died during the soak; see " << (m_dir / "server.log");
    ASSERT_GT(samples.size(), 20u);

    // Warm-up: a quarter of the run, and at least until the ring has been filled three times over
    // (before that its growth is data, not a leak).
    const std::uint64_t ring = server::ServerOptions{}.ringFrames;
    const double filledS = timeOfFrames(samples, 3 * ring);
    const double warmS = std::max(0.25 * seconds, filledS);
    const double rate = static_cast<double>(samples.back().seq - samples.front().seq) / (samples.back().tS - samples.front().tS);
    ASSERT_TRUE(filledS >= 0 && warmS <= 0.5 * seconds)
        << "the server made " << rate << " frames/s: its ring of " << ring << " frames is not filled 3 times by half the run";
    const long warmKib = maxRss(samples, warmS - 0.05 * seconds, warmS);
    const long endKib = maxRss(samples, 0.95 * seconds, seconds);
    std::printf("soak: %.0f s, %.0f frames/s, server RSS %ld KiB at warm-up (%.1f s), %ld KiB at the end (%+.2f %%)\n",
                seconds, rate, warmKib, warmS, endKib, 100.0 * (endKib - warmKib) / warmKib);
    EXPECT_LE(endKib, warmKib * 1.05) << "server RSS grew from " << warmKib << " KiB to " << endKib << " KiB";

    for (const auto &c : clients) {
        const auto &st = c->stats();
        std::printf("soak: %-13s frames %8llu missed %8llu timeouts %3llu reconnects %5llu changes %3llu\n", c->name().c_str(),
                    static_cast<unsigned long long>(st.frames), static_cast<unsigned long long>(st.missed),
                    static_cast<unsigned long long>(st.timeouts), static_cast<unsigned long long>(st.reconnects),
                    static_cast<unsigned long long>(st.changes));
        EXPECT_EQ(st.failure, "");
        if (c->role() == ClientRole::KeepUp) {
            EXPECT_GT(st.frames, static_cast<std::uint64_t>(seconds)) << c->name();
            EXPECT_EQ(st.missed, 0u) << c->name() << " kept up and still lost frames";
            EXPECT_EQ(st.timeouts, 0u) << c->name() << " waited 2 s for a frame";
        }
        if (c->role() == ClientRole::Configurer) {
            EXPECT_GE(st.changes, 4u);
        }
        if (c->role() == ClientRole::Vanishing) {
            EXPECT_GT(st.reconnects, 10u);
        }
    }

    // The recorder ended by itself: its last line counts frames written and missed.
    EXPECT_EQ(recorder.wait(30000), 0) << "radar-record failed; see " << (m_dir / "record.log");
    std::string line, last;
    while (recorder.readLine(line, 1000))
        last = line;
    std::smatch m;
    static const std::regex counts("frames written ([0-9]+), frames missed ([0-9]+)");
    ASSERT_TRUE(std::regex_search(last, m, counts)) << "radar-record's last line: \"" << last << "\"";
    std::printf("soak: radar-record frames written %s, missed %s\n", m[1].str().c_str(), m[2].str().c_str());
    EXPECT_GT(std::stoull(m[1]), static_cast<unsigned long long>(seconds));
    EXPECT_EQ(m[2], "0");

    // Alive and answering, to an old connection and a new one; then a clean stop.
    std::string answer;
    EXPECT_TRUE(control.query("*IDN?", answer, error)) << error;
    client::SyncClient fresh;
    ASSERT_TRUE(fresh.connect(address, 5000, error)) << error;
    EXPECT_TRUE(fresh.query("SYST:ERR?", answer, error)) << error;
    EXPECT_EQ(answer.rfind("0,", 0), 0u) << answer;
    EXPECT_EQ(m_server.terminate(10000), 0);
}

} // namespace
} // namespace radar::soak
