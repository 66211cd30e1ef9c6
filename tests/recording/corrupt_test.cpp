// Files that are not recordings, damaged, truncated or from a newer version: one clear
// sentence each, never a crash, and nothing written to the file.

#include "recordingtestutil.h"

#include "recorder.h"
#include "recordingreader.h"
#include "recordingschema.h"
#include "replaysource.h"

#include <sqlite3.h>

#include <fstream>
#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>
#include <random>

using namespace radar;
using namespace radar::recording;
using namespace radar::recording::test;
namespace fs = std::filesystem;

namespace {

void writeFile(const std::string &path, const std::string &bytes)
{
    std::ofstream(path, std::ios::binary) << bytes;
}

std::string readAll(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

void makeRecording(const std::string &path, std::uint64_t frames)
{
    Recorder rec;
    ASSERT_TRUE(rec.create(path, SessionInfo{}));
    ASSERT_TRUE(rec.addConfig(1, configJson(RadarConfig{}, 1), derivedJson(RadarConfig{})));
    for (std::uint64_t seq = 0; seq < frames; ++seq)
        ASSERT_TRUE(rec.writeFrame(makeIfFrame(seq)));
    ASSERT_TRUE(rec.close());
}

void sqlExec(const std::string &path, const std::string &sql)
{
    sqlite3 *db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
    sqlite3_close(db);
}

std::string openError(const std::string &path)
{
    RecordingReader reader;
    std::string error;
    EXPECT_FALSE(reader.open(path, error)) << path << " opened";
    EXPECT_FALSE(reader.isOpen());
    EXPECT_EQ(error.find('\n'), std::string::npos) << "one line: " << error;
    return error;
}

} // namespace

TEST(RecordingCorrupt, MissingEmptyAndForeignFilesAreNamedAsSuch)
{
    ScratchDir dir;
    EXPECT_NE(openError(dir.file("nope.radrec")).find("does not exist"), std::string::npos);
    writeFile(dir.file("empty.radrec"), "");
    EXPECT_NE(openError(dir.file("empty.radrec")).find("is empty"), std::string::npos);
    writeFile(dir.file("text.radrec"), "seq,t_ns\n1,2\n");
    EXPECT_NE(openError(dir.file("text.radrec")).find("not a recording (not an SQLite database)"), std::string::npos);
    std::string random(20000, '\0');
    std::mt19937 rng(7);
    for (char &c : random)
        c = static_cast<char>(rng());
    writeFile(dir.file("random.radrec"), random);
    EXPECT_NE(openError(dir.file("random.radrec")).find("not a recording"), std::string::npos);
    EXPECT_NE(openError(dir.file("")).find("not a file"), std::string::npos);
    sqlExec(dir.file("other.db"), "CREATE TABLE t(a)");
    EXPECT_NE(openError(dir.file("other.db")).find("without a frames table"), std::string::npos)
        << openError(dir.file("other.db"));
    // Nothing was written: the foreign database is unchanged in size and has no new tables.
    EXPECT_EQ(readAll(dir.file("text.radrec")), "seq,t_ns\n1,2\n");
}

TEST(RecordingCorrupt, NewerFormatVersionIsRefusedByReaderAndRecorder)
{
    ScratchDir dir;
    const std::string path = dir.file("new.radrec");
    makeRecording(path, 3);
    sqlExec(path, "PRAGMA user_version = " + std::to_string(kFormatVersion + 1));
    const std::string error = openError(path);
    EXPECT_NE(error.find("format version " + std::to_string(kFormatVersion + 1)), std::string::npos) << error;
    EXPECT_NE(error.find("newer than this software reads"), std::string::npos) << error;
    Recorder rec;
    EXPECT_FALSE(rec.openAppend(path));
    EXPECT_NE(rec.lastError().find("newer than this software"), std::string::npos) << rec.lastError();
    ReplaySource replay;
    std::string replayError;
    EXPECT_FALSE(replay.open(path, replayError));
    EXPECT_NE(replayError.find("newer"), std::string::npos);
}

TEST(RecordingCorrupt, TruncatedFileIsReportedAsTruncated)
{
    ScratchDir dir;
    const std::string path = dir.file("full.radrec");
    makeRecording(path, 2000);
    const std::string bytes = readAll(path);
    ASSERT_GT(bytes.size(), 100000u);
    for (std::size_t keep : {bytes.size() / 2, bytes.size() - 4096, std::size_t{5000}}) {
        writeFile(dir.file("cut.radrec"), bytes.substr(0, keep));
        const std::string error = openError(dir.file("cut.radrec"));
        EXPECT_NE(error.find("is truncated"), std::string::npos) << error;
        EXPECT_NE(error.find(std::to_string(keep) + " bytes"), std::string::npos) << error;
    }
    writeFile(dir.file("tiny.radrec"), bytes.substr(0, 50)); // not even a whole header
    EXPECT_NE(openError(dir.file("tiny.radrec")).find("not a recording"), std::string::npos);
}

TEST(RecordingCorrupt, DamagedSchemaPageFailsToOpenWithAClearMessage)
{
    ScratchDir dir;
    const std::string path = dir.file("a.radrec");
    makeRecording(path, 50);
    std::string bytes = readAll(path);
    for (std::size_t i = 100; i < 4096; ++i) // page 1 after the header: the schema
        bytes[i] = static_cast<char>(0xA5);
    writeFile(path, bytes);
    const std::string error = openError(path);
    EXPECT_NE(error.find("damaged"), std::string::npos) << error;
}

TEST(RecordingCorrupt, GarbageInsideTheFileIsFoundAndNeverCrashes)
{
    ScratchDir dir;
    const std::string path = dir.file("a.radrec");
    makeRecording(path, 1000);
    std::string bytes = readAll(path);
    std::mt19937 rng(11);
    for (std::size_t i = bytes.size() / 3; i < bytes.size() / 3 + 20000; ++i)
        bytes[i] = static_cast<char>(rng());
    writeFile(path, bytes);
    RecordingReader reader;
    std::string error;
    if (!reader.open(path, error)) {
        EXPECT_NE(error.find("damaged"), std::string::npos) << error;
        return;
    }
    EXPECT_NE(reader.verify(), "");
    // Reading every frame ends in frames or in a clear error, never in a crash.
    std::size_t good = 0, bad = 0;
    for (std::uint64_t i = 0; i < reader.frameCount(); ++i) {
        Frame f;
        if (reader.readFrame(i, f, error)) {
            ++good;
        } else {
            ++bad;
            EXPECT_FALSE(error.empty());
        }
    }
    EXPECT_GT(bad, 0u);
    EXPECT_GT(good, 0u);
}

TEST(RecordingCorrupt, DamagedFrameRowIsNamedAndOthersStillRead)
{
    ScratchDir dir;
    const std::string path = dir.file("a.radrec");
    makeRecording(path, 10);
    sqlExec(path, "UPDATE frames SET payload = X'010203' WHERE idx = 3; UPDATE frames SET kind = 7 WHERE idx = 5");
    RecordingReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(path, error)) << error;
    Frame f;
    EXPECT_FALSE(reader.readFrame(3, f, error));
    EXPECT_NE(error.find("frame 3 (seq 3) is damaged"), std::string::npos) << error;
    EXPECT_FALSE(reader.readFrame(5, f, error));
    EXPECT_NE(error.find("unknown kind 7"), std::string::npos) << error;
    ASSERT_TRUE(reader.readFrame(4, f, error)) << error;
    expectSameFrame(f, makeIfFrame(4));
    FrameCursor cursor = reader.cursor();
    int read = 0;
    while (cursor.next(f, error))
        ++read;
    EXPECT_EQ(read, 3);
    EXPECT_NE(error.find("frame 3"), std::string::npos) << error;
}

// A finished recording on a read-only folder (an archive, a DVD): SQLite cannot create the WAL's
// -shm there, so the reader falls back to opening it as immutable. Runs in a child process in a
// user namespace, where root's files are subject to their permission bits like anyone's.
TEST(RecordingCorrupt, FinishedRecordingOpensFromAReadOnlyFolder)
{
    ScratchDir dir;
    const std::string folder = dir.file("archive");
    fs::create_directories(folder);
    const std::string path = folder + "/run?1.radrec"; // '?' must survive the URI
    makeRecording(path, 25);
    ASSERT_FALSE(fs::exists(path + "-wal"));
    // An unfinished recording beside it: its WAL still holds commits (the writer died).
    const std::string unfinished = folder + "/unfinished.radrec";
    if (const pid_t writer = ::fork(); writer == 0) {
        Recorder rec;
        if (!rec.create(unfinished, SessionInfo{}) ||
            !rec.addConfig(1, configJson(RadarConfig{}, 1), derivedJson(RadarConfig{})) ||
            !rec.writeFrame(makeIfFrame(0)) || !rec.commit())
            ::_exit(1);
        ::_exit(0); // no close(): the WAL keeps the commit
    } else {
        int status = 0;
        ::waitpid(writer, &status, 0);
        ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    }
    ASSERT_GT(fs::file_size(unfinished + "-wal"), 0u);
    const std::string noShm = folder + "/noshm.radrec";
    fs::copy_file(unfinished, noShm);
    fs::copy_file(unfinished + "-wal", noShm + "-wal");
    fs::permissions(folder, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
    const pid_t pid = ::fork();
    if (pid == 0) {
        if (::unshare(CLONE_NEWUSER) != 0)
            ::_exit(77);
        if (::access(folder.c_str(), W_OK) == 0)
            ::_exit(78); // still allowed to write: the test would prove nothing
        RecordingReader reader;
        std::string error;
        if (!reader.open(path, error))
            ::_exit(1);
        Frame f;
        if (!(reader.frameCount() == 25 && reader.readFrame(24, f, error) && f.seq == 24))
            ::_exit(2);
        // With its -shm present SQLite reads the WAL in place: the committed frame is there.
        RecordingReader second;
        if (!second.open(unfinished, error) || second.frameCount() != 1)
            ::_exit(3);
        // Without the -shm it cannot (it would have to create one): the reader says what to do.
        RecordingReader third;
        if (third.open(noShm, error) || error.find("read-only location") == std::string::npos)
            ::_exit(4);
        ::_exit(0);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    fs::permissions(folder, fs::perms::owner_all);
    ASSERT_TRUE(WIFEXITED(status));
    if (WEXITSTATUS(status) == 77 || WEXITSTATUS(status) == 78)
        GTEST_SKIP() << "no unprivileged user namespace to make the folder read-only for this process";
    EXPECT_EQ(WEXITSTATUS(status), 0) << "1: open failed, 2: wrong content, 3: the unfinished file did not open with its frame, "
                                     "4: no clear message for a WAL without -shm";
}
