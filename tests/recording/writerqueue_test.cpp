// The writer queue's memory is bounded in bytes: frames of 2 KB and of 64 KB share one budget.
// The writer is held up for real (another connection holds the file's write lock, as a slow
// disk would), so the queue fills deterministically; every frame handed over is then either in
// the recording or inside a gap, the trailing drops included.

#include "recordingtestutil.h"

#include "framewriterqueue.h"
#include "recorder.h"
#include "recordingreader.h"
#include "sqlitedb.h"

#include <sqlite3.h>

#include <set>

using namespace radar;
using namespace radar::recording;
using namespace radar::recording::test;

namespace {

constexpr std::size_t kBig = 32768;   // 64 KB of int16 codes
constexpr std::size_t kSmall = 1024;  // 2 KB

// Holds the recording's write lock while alive: the recorder's next transaction waits (its busy
// timeout is 2 s), exactly as it waits for a slow disk. Released well within that timeout.
class WriteLock {
public:
    explicit WriteLock(const std::string &path)
    {
        std::string error;
        ok = m_db.open(path, SQLITE_OPEN_READWRITE, error) && m_db.exec("BEGIN IMMEDIATE", error);
        why = error;
    }
    ~WriteLock() { release(); }
    void release()
    {
        std::string ignored;
        if (m_db.isOpen())
            m_db.exec("ROLLBACK", ignored);
        m_db.close();
    }
    bool ok = false;
    std::string why;

private:
    SqliteDb m_db;
};

std::set<std::uint64_t> recordedSeqs(const std::string &path, std::uint64_t &missedInGaps)
{
    RecordingReader reader;
    std::string error;
    std::set<std::uint64_t> seqs;
    missedInGaps = 0;
    if (!reader.open(path, error)) {
        ADD_FAILURE() << error;
        return seqs;
    }
    FrameCursor cursor = reader.cursor();
    Frame f;
    while (cursor.next(f, error))
        seqs.insert(f.seq);
    std::vector<GapRecord> gaps;
    EXPECT_TRUE(reader.gaps(gaps, error)) << error;
    for (const GapRecord &g : gaps)
        missedInGaps += g.missed();
    return seqs;
}

} // namespace

TEST(RecordingWriterQueue, HoldsAtMostItsCapacityInBytesWhateverTheFrameSize)
{
    ScratchDir dir;
    const std::string path = dir.file("bytes.radrec");
    Recorder rec;
    ASSERT_TRUE(rec.create(path, SessionInfo{}));
    ASSERT_TRUE(rec.addConfig(1, configJson(RadarConfig{}, 1), derivedJson(RadarConfig{})));
    ASSERT_TRUE(rec.commit()); // the recorder holds no transaction, so the lock below is ours
    const std::size_t bigBytes = FrameWriterQueue::frameBytes(makeIfFrame(0, 1, kBig));
    const std::size_t capacity = 1u << 20; // 1 MiB: 16 big frames
    std::uint64_t pushed = 0, heldMost = 0;
    {
        FrameWriterQueue queue(rec, capacity);
        WriteLock lock(path);
        ASSERT_TRUE(lock.ok) << lock.why;
        // 200 big frames (12.5 MiB) while the writer cannot write: at most 1 MiB may wait.
        for (std::uint64_t seq = 0; seq < 200; ++seq, ++pushed) {
            ASSERT_TRUE(queue.push(makeIfFrame(seq, 1, kBig)));
            heldMost = std::max<std::uint64_t>(heldMost, queue.queued());
            ASSERT_LE(queue.queuedBytes(), capacity);
        }
        const std::uint64_t droppedBefore = queue.dropped();
        lock.release();
        ASSERT_TRUE(queue.finish()) << queue.error();
        EXPECT_LE(queue.peakBytes(), capacity);
        // The frames that waited (plus the one being written) were the ones the bytes allow.
        EXPECT_LE(heldMost, capacity / bigBytes + 1);
        EXPECT_GT(droppedBefore, 100u) << "the writer was never held up: the test proves nothing";
        EXPECT_EQ(rec.framesWritten() + queue.dropped(), pushed);
    }
    ASSERT_TRUE(rec.close()) << rec.error();
    std::uint64_t missed = 0;
    const auto seqs = recordedSeqs(path, missed);
    EXPECT_EQ(seqs.size(), rec.framesWritten());
    // Every frame handed over is recorded or inside a gap, the drops at the end included.
    EXPECT_EQ(seqs.size() + missed, pushed);
}

TEST(RecordingWriterQueue, SmallFramesShareTheSameByteBudget)
{
    ScratchDir dir;
    const std::string path = dir.file("small.radrec");
    Recorder rec;
    ASSERT_TRUE(rec.create(path, SessionInfo{}));
    ASSERT_TRUE(rec.addConfig(1, configJson(RadarConfig{}, 1), derivedJson(RadarConfig{})));
    ASSERT_TRUE(rec.commit());
    const std::size_t smallBytes = FrameWriterQueue::frameBytes(makeIfFrame(0, 1, kSmall));
    const std::size_t capacity = 1u << 20;
    std::uint64_t heldMost = 0;
    FrameWriterQueue queue(rec, capacity);
    {
        WriteLock lock(path);
        ASSERT_TRUE(lock.ok) << lock.why;
        for (std::uint64_t seq = 0; seq < 2000; ++seq) {
            ASSERT_TRUE(queue.push(makeIfFrame(seq, 1, kSmall)));
            heldMost = std::max<std::uint64_t>(heldMost, queue.queued());
        }
        EXPECT_LE(queue.queuedBytes(), capacity);
    }
    ASSERT_TRUE(queue.finish()) << queue.error();
    EXPECT_LE(heldMost, capacity / smallBytes + 1);
    EXPECT_GE(heldMost, capacity / smallBytes - 1) << "small frames were dropped while bytes were left";
    EXPECT_EQ(rec.framesWritten() + queue.dropped(), 2000u);
    EXPECT_EQ(rec.framesMissed(), queue.dropped());
}

// A writer that keeps up loses nothing: with room for every frame, none is dropped, whatever
// the mix of sizes, and the file holds them all.
TEST(RecordingWriterQueue, WriterThatKeepsUpLosesNothing)
{
    ScratchDir dir;
    const std::string path = dir.file("keepsup.radrec");
    Recorder rec;
    ASSERT_TRUE(rec.create(path, SessionInfo{}));
    ASSERT_TRUE(rec.addConfig(1, configJson(RadarConfig{}, 1), derivedJson(RadarConfig{})));
    std::size_t total = 0;
    std::vector<Frame> frames;
    for (std::uint64_t seq = 0; seq < 300; ++seq) {
        frames.push_back(makeIfFrame(seq, 1, seq % 3 == 0 ? kBig : kSmall));
        total += FrameWriterQueue::frameBytes(frames.back());
    }
    FrameWriterQueue queue(rec, total);
    for (Frame &f : frames)
        ASSERT_TRUE(queue.push(std::move(f)));
    ASSERT_TRUE(queue.finish()) << queue.error();
    EXPECT_EQ(queue.dropped(), 0u);
    EXPECT_EQ(rec.framesWritten(), 300u);
    ASSERT_TRUE(rec.close());
    std::uint64_t missed = 0;
    EXPECT_EQ(recordedSeqs(path, missed).size(), 300u);
    EXPECT_EQ(missed, 0u);
}

// A configuration goes through the queue too, ahead of its frames: the fetch loop hands it over
// and goes on at once even while a commit (here: another connection's lock) holds the file.
TEST(RecordingWriterQueue, AConfigurationIsQueuedAheadOfItsFramesWithoutWaitingForTheDisk)
{
    ScratchDir dir;
    const std::string path = dir.file("config.radrec");
    Recorder rec;
    ASSERT_TRUE(rec.create(path, SessionInfo{}));
    ASSERT_TRUE(rec.addConfig(1, configJson(RadarConfig{}, 1), derivedJson(RadarConfig{})));
    ASSERT_TRUE(rec.commit());
    RadarConfig second;
    second.processing.padding = 2;
    {
        FrameWriterQueue queue(rec);
        WriteLock lock(path);
        ASSERT_TRUE(lock.ok) << lock.why;
        ASSERT_TRUE(queue.push(makeIfFrame(0, 1)));
        ASSERT_TRUE(queue.pushConfig(2, configJson(second, 2), derivedJson(second)));
        for (std::uint64_t seq = 1; seq < 50; ++seq)
            ASSERT_TRUE(queue.push(makeIfFrame(seq, 2)));
        // Not rec.hasConfig(): the recorder's lock is the writer's, held while the disk is busy.
        EXPECT_GT(queue.queued(), 40u) << "the writer was never held up: the test proves nothing";
        lock.release();
        ASSERT_TRUE(queue.finish()) << queue.error();
        EXPECT_EQ(queue.dropped(), 0u);
        EXPECT_EQ(queue.rejected(), 0u) << queue.error();
    }
    ASSERT_TRUE(rec.close()) << rec.error();
    std::uint64_t missed = 0;
    EXPECT_EQ(recordedSeqs(path, missed).size(), 50u);
    EXPECT_EQ(missed, 0u);
    RecordingReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(path, error)) << error;
    ASSERT_EQ(reader.configs().size(), 2u);
    EXPECT_EQ(reader.configs().back().configId, 2u);
}

TEST(RecordingWriterQueue, AConfigurationTheRecorderRefusesFailsTheQueueWithTheReason)
{
    ScratchDir dir;
    const std::string path = dir.file("badconfig.radrec");
    Recorder rec;
    ASSERT_TRUE(rec.create(path, SessionInfo{}));
    FrameWriterQueue queue(rec);
    ASSERT_TRUE(queue.pushConfig(1, "not json", derivedJson(RadarConfig{})));
    EXPECT_FALSE(queue.finish());
    EXPECT_NE(queue.error().find("config_id 1"), std::string::npos) << queue.error();
    EXPECT_FALSE(queue.push(makeIfFrame(0, 1)));
}
