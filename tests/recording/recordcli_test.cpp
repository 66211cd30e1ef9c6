// radar-record end to end against a real lambda-radard (sim backend): frames, configurations
// per config_id (including a change mid-recording), gaps, SIGTERM and kill -9 of the
// recorder, and the command line's exit codes. Skipped when the server is not built.

#include "recordingtestutil.h"

#include "recordingreader.h"
#include "syncclient.h"

#include <csignal>
#include <cstdio>
#include <fcntl.h>
#include <fstream>
#include <map>
#include <set>
#include <sys/wait.h>
#include <thread>

using namespace radar;
using namespace radar::recording;
using namespace radar::recording::test;

namespace {

const std::string kBin = std::string(RADAR_BINARY_DIR) + "/bin/";

struct Child {
    pid_t pid = -1;
    int out = -1; // the child's stdout
};

Child spawn(const std::vector<std::string> &args, bool captureStderr = true)
{
    int fds[2];
    if (::pipe(fds) != 0)
        return {};
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::dup2(fds[1], STDOUT_FILENO);
        if (captureStderr)
            ::dup2(fds[1], STDERR_FILENO);
        ::close(fds[0]);
        ::close(fds[1]);
        std::vector<char *> argv;
        for (const auto &a : args)
            argv.push_back(const_cast<char *>(a.c_str()));
        argv.push_back(nullptr);
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    ::close(fds[1]);
    return {pid, fds[0]};
}

std::string readLine(int fd)
{
    std::string line;
    char c;
    while (::read(fd, &c, 1) == 1 && c != '\n')
        line += c;
    return line;
}

std::string readAllFrom(int fd)
{
    std::string s;
    char buffer[4096];
    ssize_t n;
    while ((n = ::read(fd, buffer, sizeof buffer)) > 0)
        s.append(buffer, static_cast<std::size_t>(n));
    ::close(fd);
    return s;
}

int waitExit(pid_t pid)
{
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

class RecordCliTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        if (!std::filesystem::exists(kBin + "lambda-radard") || !std::filesystem::exists(kBin + "radar-record"))
            GTEST_SKIP() << "lambda-radard or radar-record is not built";
        server = spawn({kBin + "lambda-radard", "--backend", "sim", "--listen", "127.0.0.1:0", "--quiet"}, false);
        const std::string line = readLine(server.out);
        ASSERT_EQ(line.rfind("listening on ", 0), 0u) << line;
        address = line.substr(13);
    }
    void TearDown() override
    {
        if (server.pid > 0) {
            ::kill(server.pid, SIGTERM);
            waitExit(server.pid);
            ::close(server.out);
        }
    }

    struct Result {
        int exitCode;
        std::string output;
    };
    Result record(const std::vector<std::string> &extra)
    {
        std::vector<std::string> args = {kBin + "radar-record"};
        args.insert(args.end(), extra.begin(), extra.end());
        Child c = spawn(args);
        std::string output = readAllFrom(c.out);
        return {waitExit(c.pid), output};
    }

    ScratchDir dir;
    Child server;
    std::string address;
};

// Polls the recording a child is writing until `condition` holds (20 s at most).
template <typename Condition>
bool waitFor(const std::string &path, Condition condition)
{
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (std::chrono::steady_clock::now() < deadline) {
        RecordingReader r;
        std::string e;
        if (r.open(path, e) && condition(r))
            return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
}

bool waitForFrames(const std::string &path)
{
    return waitFor(path, [](RecordingReader &r) { return r.frameCount() > 0; });
}

std::string lastLine(const std::string &s)
{
    std::string t = s;
    while (!t.empty() && t.back() == '\n')
        t.pop_back();
    return t.substr(t.rfind('\n') == std::string::npos ? 0 : t.rfind('\n') + 1);
}

} // namespace

TEST_F(RecordCliTest, RecordsTheRequestedFramesWithTheirConfiguration)
{
    const std::string out = dir.file("a.radrec");
    const Result r = record({"--connect", address, "--out", out, "--frames", "40", "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    RecordingReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(out, error)) << error;
    ASSERT_EQ(reader.frameCount(), 40u);
    EXPECT_NE(reader.session().idn.find("Lambda-SIM"), std::string::npos) << reader.session().idn;
    EXPECT_EQ(reader.session().source, "tcp://" + address);
    std::vector<GapRecord> gaps;
    ASSERT_TRUE(reader.gaps(gaps, error));
    std::uint64_t missed = 0;
    for (const auto &g : gaps)
        missed += g.missed();
    EXPECT_EQ(lastLine(r.output), "frames written 40, frames missed " + std::to_string(missed));
    FrameCursor cursor = reader.cursor();
    Frame f;
    std::uint64_t previous = 0;
    bool first = true;
    while (cursor.next(f, error)) {
        const ConfigRecord *c = reader.config(f.configId);
        ASSERT_NE(c, nullptr) << "frame seq " << f.seq << " has no configuration";
        RadarConfig config;
        ASSERT_TRUE(fromJson(nlohmann::json::parse(c->json), RadarConfig{}, config).empty());
        EXPECT_EQ(f.count(), static_cast<std::uint32_t>(config.adc.samples));
        EXPECT_EQ(nlohmann::json::parse(c->derivedJson)["fft_length"], config.adc.samples * config.processing.padding);
        EXPECT_TRUE(first || f.seq > previous);
        previous = f.seq;
        first = false;
    }
    EXPECT_TRUE(error.empty()) << error;
}

TEST_F(RecordCliTest, SpectrumKindRecordsProcessedFramesOfTheConfiguredLength)
{
    const std::string out = dir.file("s.radrec");
    const Result r = record({"--connect", address, "--out", out, "--frames", "10", "--kind", "spectrum", "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    RecordingReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(out, error)) << error;
    ASSERT_EQ(reader.frameCount(), 10u);
    Frame f;
    ASSERT_TRUE(reader.readFrame(9, f, error)) << error;
    EXPECT_EQ(f.kind, FrameKind::Spectrum);
    const auto derived = nlohmann::json::parse(reader.config(f.configId)->derivedJson);
    EXPECT_EQ(f.spectrumDb.size(), derived["bin_count"].get<std::size_t>());
}

TEST_F(RecordCliTest, ConfigurationChangeMidRecordingIsRecordedUnderItsOwnId)
{
    const std::string out = dir.file("change.radrec");
    Child rec = spawn({kBin + "radar-record", "--connect", address, "--out", out, "--quiet"});
    client::SyncClient control;
    std::string error;
    ASSERT_TRUE(control.connect(address, 5000, error)) << error;
    // Wait (on the file itself, no fixed sleeps) for frames of the first configuration, change
    // the configuration, wait for the second one to be recorded, then end the recording.
    ASSERT_TRUE(waitForFrames(out));
    ASSERT_TRUE(control.command("CONF:ADC:SAMP 256", error)) << error;
    ASSERT_TRUE(waitFor(out, [](RecordingReader &r) {
        Frame last;
        std::string e;
        return r.configs().size() == 2 && r.frameCount() > 0 && r.readFrame(r.frameCount() - 1, last, e) &&
               last.ifCodes.size() == 256;
    }));
    ::kill(rec.pid, SIGTERM);
    const std::string output = readAllFrom(rec.out);
    ASSERT_EQ(waitExit(rec.pid), 0) << output;
    control.command("*RST", error);
    RecordingReader reader;
    ASSERT_TRUE(reader.open(out, error)) << error;
    ASSERT_EQ(reader.configs().size(), 2u);
    std::map<std::uint32_t, std::size_t> samplesOf;
    for (const auto &c : reader.configs())
        samplesOf[c.configId] = nlohmann::json::parse(c.json)["samples"].get<std::size_t>();
    std::set<std::size_t> seen;
    FrameCursor cursor = reader.cursor();
    Frame f;
    while (cursor.next(f, error)) {
        EXPECT_EQ(f.ifCodes.size(), samplesOf.at(f.configId)) << "frame seq " << f.seq;
        seen.insert(f.ifCodes.size());
    }
    EXPECT_EQ(seen, (std::set<std::size_t>{256, 288}));
}

TEST_F(RecordCliTest, SigtermEndsCleanlyAndKillNineKeepsCommittedFrames)
{
    const std::string clean = dir.file("term.radrec");
    Child a = spawn({kBin + "radar-record", "--connect", address, "--out", clean, "--quiet"});
    ASSERT_TRUE(waitForFrames(clean));
    ::kill(a.pid, SIGTERM);
    const std::string output = readAllFrom(a.out);
    EXPECT_EQ(waitExit(a.pid), 0) << output;
    EXPECT_EQ(lastLine(output).rfind("frames written ", 0), 0u) << output;
    EXPECT_FALSE(std::filesystem::exists(clean + "-wal")) << "a clean end folds the WAL into the file";

    const std::string killed = dir.file("kill.radrec");
    Child b = spawn({kBin + "radar-record", "--connect", address, "--out", killed, "--quiet"});
    ASSERT_TRUE(waitForFrames(killed)); // at least one commit is in the file
    ::kill(b.pid, SIGKILL);
    EXPECT_EQ(waitExit(b.pid), 128 + SIGKILL);
    ::close(b.out);
    RecordingReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(killed, error)) << error;
    EXPECT_GT(reader.frameCount(), 0u);
    EXPECT_EQ(reader.verify(), "");
    FrameCursor cursor = reader.cursor();
    Frame f;
    std::uint64_t n = 0;
    while (cursor.next(f, error))
        ++n;
    EXPECT_EQ(n, reader.frameCount()) << error;
}

// A workbench holding the lock with acquisition running: radar-record only fetches, which the
// lock allows, and leaves acquisition running at the end.
TEST_F(RecordCliTest, RecordsBesideAClientHoldingTheLock)
{
    client::SyncClient owner;
    std::string error, answer;
    ASSERT_TRUE(owner.connect(address, 5000, error)) << error;
    ASSERT_TRUE(owner.query("SYST:LOCK:REQ?", answer, error)) << error;
    ASSERT_EQ(answer, "1");
    ASSERT_TRUE(owner.command("INIT:CONT ON", error)) << error;
    const std::string out = dir.file("locked.radrec");
    const Result r = record({"--connect", address, "--out", out, "--frames", "20", "--quiet"});
    EXPECT_EQ(r.exitCode, 0) << r.output;
    ASSERT_TRUE(owner.query("INIT:CONT?", answer, error)) << error;
    EXPECT_TRUE(answer == "1" || answer == "ON") << answer;
    RecordingReader reader;
    ASSERT_TRUE(reader.open(out, error)) << error;
    EXPECT_EQ(reader.frameCount(), 20u);
}

TEST_F(RecordCliTest, ServerVanishingMidRecordingIsARuntimeFailureThatKeepsTheFrames)
{
    const std::string out = dir.file("lost.radrec");
    Child rec = spawn({kBin + "radar-record", "--connect", address, "--out", out, "--quiet"});
    ASSERT_TRUE(waitForFrames(out));
    ::kill(server.pid, SIGKILL);
    waitExit(server.pid);
    server.pid = -1;
    const std::string output = readAllFrom(rec.out);
    EXPECT_EQ(waitExit(rec.pid), 1) << output;
    EXPECT_NE(output.find("lost the server"), std::string::npos) << output;
    EXPECT_NE(output.find("keeps the"), std::string::npos) << output;
    RecordingReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(out, error)) << error;
    EXPECT_GT(reader.frameCount(), 0u);
    EXPECT_NE(output.find("frames written "), std::string::npos) << output; // stdout, before the error on stderr
}

TEST_F(RecordCliTest, UsageAndRuntimeErrorsHaveTheirExitCodes)
{
    EXPECT_EQ(record({"--help"}).exitCode, 0);
    EXPECT_EQ(record({"--version"}).exitCode, 0);
    for (const auto &args : std::vector<std::vector<std::string>>{
             {},
             {"--connect", address},
             {"--connect", address, "--out", dir.file("x.radrec"), "--kind", "raw"},
             {"--connect", address, "--out", dir.file("x.radrec"), "--frames", "0"},
             {"--connect", address, "--out", dir.file("x.radrec"), "--frames", "3", "--seconds", "1"},
             {"--connect", "nohost", "--out", dir.file("x.radrec")},
             {"--bogus"}}) {
        const Result r = record(args);
        EXPECT_EQ(r.exitCode, 2) << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    }
    EXPECT_FALSE(std::filesystem::exists(dir.file("x.radrec")));
    const Result refused = record({"--connect", "127.0.0.1:1", "--out", dir.file("y.radrec")});
    EXPECT_EQ(refused.exitCode, 1);
    EXPECT_NE(refused.output.find("cannot connect"), std::string::npos) << refused.output;
    std::ofstream(dir.file("exists.radrec")) << "keep me";
    const Result exists = record({"--connect", address, "--out", dir.file("exists.radrec"), "--frames", "1"});
    EXPECT_EQ(exists.exitCode, 1);
    EXPECT_NE(exists.output.find("never overwritten"), std::string::npos);
}
