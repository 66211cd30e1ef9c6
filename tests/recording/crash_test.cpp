// Crash safety: a recorder killed with SIGKILL (mid-write or mid-commit), a full disk and a
// size-limited file all leave a recording that opens and holds exactly what was committed.
// The recorder runs in a forked child so that the kill is real.

#include "recordingtestutil.h"

#include "recorder.h"
#include "recordingreader.h"

#include <csignal>
#include <cstring>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace radar;
using namespace radar::recording;
using namespace radar::recording::test;

namespace {

// Every frame i of these recordings is makeIfFrame(i): check them all against that.
void expectIntactPrefix(const std::string &path, std::uint64_t atLeast)
{
    RecordingReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(path, error)) << error;
    EXPECT_GE(reader.frameCount(), atLeast);
    FrameCursor cursor = reader.cursor();
    Frame f;
    std::uint64_t i = 0;
    while (cursor.next(f, error)) {
        EXPECT_EQ(f.seq, i);
        EXPECT_EQ(f.ifCodes, makeIfFrame(i).ifCodes);
        ++i;
    }
    EXPECT_TRUE(error.empty()) << error;
    EXPECT_EQ(i, reader.frameCount());
    EXPECT_EQ(reader.verify(), "");
}

bool startRecording(Recorder &rec, const std::string &path, const RecorderOptions &options)
{
    return rec.create(path, SessionInfo{}, options) &&
           rec.addConfig(1, configJson(RadarConfig{}, 1), derivedJson(RadarConfig{}));
}

void writeAll(int fd, const void *data, std::size_t size)
{
    const char *p = static_cast<const char *>(data);
    while (size > 0) {
        const ssize_t n = ::write(fd, p, size);
        if (n <= 0)
            return;
        p += n;
        size -= static_cast<std::size_t>(n);
    }
}

// Reads 8-byte counters until `enough` is reached; returns the last one (0 if the pipe closed).
std::uint64_t readCounters(int fd, std::uint64_t enough)
{
    std::uint64_t last = 0, value = 0;
    while (last < enough && ::read(fd, &value, sizeof value) == static_cast<ssize_t>(sizeof value))
        last = value;
    return last;
}

// Child: records frames 0, 1, 2... forever, reporting framesCommitted() after each change.
// With explicit commits, only the announced commits happen (the interval is the longest the
// API allows), and after each one the child waits for the parent's go-ahead on ackFd: the
// parent's kill then lands inside that commit or just after it, never after a later commit,
// however slow a loaded machine makes the parent.
[[noreturn]] void recordForever(const std::string &path, int fd, bool explicitCommits, int ackFd)
{
    RecorderOptions options;
    options.commitInterval = std::chrono::milliseconds(5);
    options.commitFrames = 37;
    options.backgroundCommit = !explicitCommits;
    if (explicitCommits) {
        options.commitFrames = 1u << 30;
        options.commitInterval = std::chrono::milliseconds(1000);
    }
    Recorder rec;
    if (!startRecording(rec, path, options))
        ::_exit(3);
    std::uint64_t reported = 0;
    for (std::uint64_t seq = 0;; ++seq) {
        if (!rec.writeFrame(makeIfFrame(seq)))
            ::_exit(4);
        if (explicitCommits && seq % 50 == 49) {
            // Tell the parent a commit of frames up to seq is starting, then commit.
            const std::uint64_t announce = (seq + 1) | (1ULL << 63);
            writeAll(fd, &announce, sizeof announce);
            if (!rec.commit())
                ::_exit(5);
            char go = 0;
            if (::read(ackFd, &go, 1) != 1)
                ::_exit(6);
        }
        const std::uint64_t committed = rec.framesCommitted();
        if (committed != reported) {
            reported = committed;
            writeAll(fd, &reported, sizeof reported);
        }
    }
}

pid_t spawnRecorder(const std::string &path, int &readFd, bool explicitCommits, int *ackFd = nullptr)
{
    int fds[2], acks[2];
    if (::pipe(fds) != 0)
        return -1;
    if (::pipe(acks) != 0) {
        ::close(fds[0]);
        ::close(fds[1]);
        return -1;
    }
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::close(fds[0]);
        ::close(acks[1]);
        recordForever(path, fds[1], explicitCommits, acks[0]);
    }
    ::close(fds[1]);
    ::close(acks[0]);
    readFd = fds[0];
    if (ackFd)
        *ackFd = acks[1];
    else
        ::close(acks[1]);
    return pid;
}

void killAndReap(pid_t pid)
{
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the recorder child ended on its own";
}

std::uint64_t drainCounters(int fd, std::uint64_t last)
{
    std::uint64_t value = 0;
    while (::read(fd, &value, sizeof value) == static_cast<ssize_t>(sizeof value))
        if (!(value >> 63))
            last = value;
    ::close(fd);
    return last;
}

} // namespace

TEST(RecordingCrash, KillNineWhileWritingKeepsEveryCommittedFrame)
{
    ScratchDir dir;
    for (int round = 0; round < 5; ++round) {
        const std::string path = dir.file("kill" + std::to_string(round) + ".radrec");
        int fd = -1;
        const pid_t pid = spawnRecorder(path, fd, false);
        ASSERT_GT(pid, 0);
        // Kill at a different point each round, after some commits have happened.
        const std::uint64_t seen = readCounters(fd, 100 + 173 * static_cast<std::uint64_t>(round));
        killAndReap(pid);
        const std::uint64_t committed = drainCounters(fd, seen);
        ASSERT_GT(committed, 0u);
        expectIntactPrefix(path, committed);
    }
}

// Kill as the child announces a commit: the batch is in the file entirely or not at all.
TEST(RecordingCrash, KillDuringCommitIsAllOrNothing)
{
    ScratchDir dir;
    for (int round = 0; round < 5; ++round) {
        const std::string path = dir.file("commit" + std::to_string(round) + ".radrec");
        int fd = -1, ack = -1;
        const pid_t pid = spawnRecorder(path, fd, true, &ack);
        ASSERT_GT(pid, 0);
        std::uint64_t value = 0, announced = 0, committed = 0;
        const int commitsBeforeKill = 2 + round;
        int announcements = 0;
        while (::read(fd, &value, sizeof value) == static_cast<ssize_t>(sizeof value)) {
            if (value >> 63) {
                announced = value & ~(1ULL << 63);
                if (++announcements == commitsBeforeKill)
                    break;
                const char go = 1;
                writeAll(ack, &go, 1);
            } else {
                committed = value;
            }
        }
        ASSERT_EQ(announcements, commitsBeforeKill);
        killAndReap(pid);
        ::close(fd);
        ::close(ack);
        RecordingReader reader;
        std::string error;
        ASSERT_TRUE(reader.open(path, error)) << error;
        EXPECT_TRUE(reader.frameCount() == committed || reader.frameCount() == announced)
            << reader.frameCount() << " frames, expected " << committed << " or " << announced;
        expectIntactPrefix(path, committed);
    }
}

TEST(RecordingCrash, FullFileStopsRecordingCleanlyAndKeepsTheCommittedFrames)
{
    ScratchDir dir;
    const std::string path = dir.file("full.radrec");
    RecorderOptions options;
    options.maxPageCount = 80; // 320 KiB: a "disk" that fills after a few hundred frames
    options.commitFrames = 50;
    Recorder rec;
    ASSERT_TRUE(startRecording(rec, path, options)) << rec.lastError();
    std::uint64_t seq = 0;
    while (rec.writeFrame(makeIfFrame(seq)) && seq < 100000)
        ++seq;
    ASSERT_TRUE(rec.failed()) << "the size limit was never hit";
    RecordProperty("message", rec.error());
    EXPECT_NE(rec.error().find("disk is full"), std::string::npos) << rec.error();
    EXPECT_NE(rec.error().find("keeps the " + std::to_string(rec.framesCommitted()) + " frames"), std::string::npos)
        << rec.error();
    const std::uint64_t committed = rec.framesCommitted();
    EXPECT_GT(committed, 0u);
    EXPECT_LE(committed, seq);
    // Further writes are refused with the same clear reason, and change nothing.
    EXPECT_FALSE(rec.writeFrame(makeIfFrame(seq + 1)));
    EXPECT_NE(rec.lastError().find("recording has stopped"), std::string::npos);
    rec.close();
    expectIntactPrefix(path, committed);
    RecordingReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(path, error));
    EXPECT_EQ(reader.frameCount(), committed);
}

// A real write failure from the kernel: the child may not grow any file beyond 1 MiB.
TEST(RecordingCrash, WriteErrorFromTheFileSystemStopsRecordingCleanly)
{
    ScratchDir dir;
    const std::string path = dir.file("fsize.radrec");
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::close(fds[0]);
        std::signal(SIGXFSZ, SIG_IGN); // get EFBIG from write() instead of being killed
        const rlimit limit{1 << 20, 1 << 20};
        ::setrlimit(RLIMIT_FSIZE, &limit);
        RecorderOptions options;
        options.commitFrames = 100;
        Recorder rec;
        if (!startRecording(rec, path, options))
            ::_exit(3);
        for (std::uint64_t seq = 0; seq < 1000000 && rec.writeFrame(makeIfFrame(seq)); ++seq) {
        }
        const std::uint64_t committed = rec.framesCommitted();
        writeAll(fds[1], &committed, sizeof committed);
        const std::string message = rec.error();
        writeAll(fds[1], message.data(), message.size());
        rec.close();
        ::_exit(rec.failed() ? 0 : 6);
    }
    ::close(fds[1]);
    std::uint64_t committed = 0;
    ASSERT_EQ(::read(fds[0], &committed, sizeof committed), static_cast<ssize_t>(sizeof committed));
    std::string message;
    char buffer[512];
    ssize_t n;
    while ((n = ::read(fds[0], buffer, sizeof buffer)) > 0)
        message.append(buffer, static_cast<std::size_t>(n));
    ::close(fds[0]);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status)) << "the recorder child crashed";
    ASSERT_EQ(WEXITSTATUS(status), 0) << "the recorder did not stop on the write error";
    RecordProperty("message", message);
    EXPECT_NE(message.find("recording stopped"), std::string::npos) << message;
    EXPECT_NE(message.find("disk"), std::string::npos) << message;
    EXPECT_GT(committed, 0u);
    expectIntactPrefix(path, committed);
}
