// ReplaySource timing logic with a manual clock: real-time pacing and speed, pause, seeks by
// index, seq and time, loop, as fast as possible, monotonic seq/time for serving on the wire.

#include "recordingtestutil.h"

#include "manualclock.h"
#include "recorder.h"
#include "replaysource.h"
#include "sqlitedb.h"

#include <sqlite3.h>

using namespace radar;
using namespace radar::recording;
using namespace radar::recording::test;

namespace {

constexpr std::int64_t kMs = 1'000'000;

// Frames seq 0..9 then 12..14 (a gap of two), 1 ms apart in recorded time (makeIfFrame).
class ReplayTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        path = dir.file("r.radrec");
        Recorder rec;
        ASSERT_TRUE(rec.create(path, SessionInfo{}));
        ASSERT_TRUE(rec.addConfig(1, configJson(RadarConfig{}, 1), derivedJson(RadarConfig{})));
        for (std::uint64_t seq = 0; seq < 15; ++seq) {
            if (seq < 10 || seq >= 12) {
                ASSERT_TRUE(rec.writeFrame(makeIfFrame(seq)));
            }
        }
        ASSERT_TRUE(rec.close());
        std::string error;
        ASSERT_TRUE(source.open(path, error)) << error;
    }

    std::uint64_t pollSeq()
    {
        Frame f;
        EXPECT_TRUE(source.poll(f)) << "no frame due at " << clock.nowNs();
        return f.seq;
    }
    bool nothingDue()
    {
        Frame f;
        return !source.poll(f);
    }

    ScratchDir dir;
    std::string path;
    ManualClock clock{5 * kMs};
    ReplaySource source{&clock};
};

} // namespace

TEST_F(ReplayTest, RealTimePacingFollowsRecordedTimes)
{
    EXPECT_EQ(source.frameCount(), 13u);
    EXPECT_EQ(pollSeq(), 0u); // the first frame is due at once
    EXPECT_TRUE(nothingDue());
    EXPECT_EQ(source.nsUntilNext(), kMs);
    clock.advance(kMs - 1);
    EXPECT_TRUE(nothingDue());
    clock.advance(1);
    EXPECT_EQ(pollSeq(), 1u);
    // Late consumer: every frame that became due comes, in order, with no skipping.
    clock.advance(3 * kMs);
    EXPECT_EQ(pollSeq(), 2u);
    EXPECT_EQ(pollSeq(), 3u);
    EXPECT_EQ(pollSeq(), 4u);
    EXPECT_TRUE(nothingDue());
    // The recorded gap (seq 10, 11 missing) is 3 ms between seq 9 and 12.
    clock.advance(5 * kMs);
    for (std::uint64_t seq = 5; seq <= 9; ++seq)
        EXPECT_EQ(pollSeq(), seq);
    EXPECT_EQ(source.nsUntilNext(), 3 * kMs);
}

TEST_F(ReplayTest, SpeedScalesTheIntervals)
{
    ASSERT_TRUE(source.setSpeed(4.0));
    EXPECT_EQ(pollSeq(), 0u);
    EXPECT_EQ(source.nsUntilNext(), kMs / 4);
    clock.advance(kMs / 4);
    EXPECT_EQ(pollSeq(), 1u);
    // Slowing down mid-wait keeps the part already waited.
    clock.advance(kMs / 8); // half of the next interval at 4x
    ASSERT_TRUE(source.setSpeed(0.5));
    EXPECT_EQ(source.nsUntilNext(), kMs); // the remaining 0.5 ms of recording at half speed
    EXPECT_FALSE(source.setSpeed(0.0));
    EXPECT_FALSE(source.setSpeed(-1.0));
    EXPECT_FALSE(source.setSpeed(std::nan("")));
    EXPECT_NE(source.lastError().find("factor > 0"), std::string::npos) << source.lastError();
    EXPECT_DOUBLE_EQ(source.speed(), 0.5);
}

TEST_F(ReplayTest, PauseFreezesTheRecordingClock)
{
    EXPECT_EQ(pollSeq(), 0u);
    clock.advance(kMs * 4 / 10);
    source.pause();
    EXPECT_TRUE(source.paused());
    clock.advance(50 * kMs);
    EXPECT_TRUE(nothingDue());
    EXPECT_FALSE(source.nsUntilNext().has_value());
    source.play();
    EXPECT_EQ(source.nsUntilNext(), kMs * 6 / 10);
    clock.advance(kMs * 6 / 10);
    EXPECT_EQ(pollSeq(), 1u);
}

TEST_F(ReplayTest, SeeksByIndexSeqAndTime)
{
    ASSERT_TRUE(source.seekSeq(11)); // missed: the next one recorded is 12
    EXPECT_EQ(source.position(), 10u);
    EXPECT_EQ(pollSeq(), 12u);
    EXPECT_EQ(source.nsUntilNext(), kMs);
    ASSERT_TRUE(source.seekTime(makeIfFrame(4).tNs - 1));
    EXPECT_EQ(pollSeq(), 4u);
    ASSERT_TRUE(source.seekIndex(2));
    EXPECT_EQ(pollSeq(), 2u);
    // Out of range: refused, position unchanged.
    EXPECT_FALSE(source.seekIndex(13));
    EXPECT_NE(source.lastError().find("outside the recording"), std::string::npos);
    EXPECT_FALSE(source.seekSeq(15));
    EXPECT_FALSE(source.seekTime(makeIfFrame(14).tNs + 1));
    EXPECT_NE(source.lastError().find("ends at"), std::string::npos) << source.lastError();
    EXPECT_EQ(source.position(), 3u);
    clock.advance(kMs);
    EXPECT_EQ(pollSeq(), 3u);
    // Seeking while paused moves the position but plays nothing until play().
    source.pause();
    ASSERT_TRUE(source.seekIndex(0));
    EXPECT_TRUE(nothingDue());
    source.play();
    EXPECT_EQ(pollSeq(), 0u);
}

TEST_F(ReplayTest, EndsWithoutLoopAndLoopsWithOne)
{
    source.setAsFastAsPossible(true);
    int n = 0;
    Frame f;
    while (source.poll(f))
        ++n;
    EXPECT_EQ(n, 13);
    EXPECT_TRUE(source.atEnd());
    EXPECT_FALSE(source.nextConfigId().has_value());
    EXPECT_EQ(source.error(), "");
    EXPECT_EQ(clock.nowNs(), 5 * kMs); // as fast as possible never waits
    // Turning loop on after the end starts over.
    source.setLoop(true);
    EXPECT_FALSE(source.atEnd());
    EXPECT_EQ(pollSeq(), 0u);
    EXPECT_EQ(source.loops(), 1u);
}

TEST_F(ReplayTest, LoopInRealTimeStepsOneFramePeriodAcrossTheWrap)
{
    source.setLoop(true);
    ASSERT_TRUE(source.seekIndex(12)); // the last frame, seq 14
    EXPECT_EQ(pollSeq(), 14u);
    // Mean period: 14 ms over 12 intervals.
    EXPECT_EQ(source.nsUntilNext(), 14 * kMs / 12);
    clock.advance(14 * kMs / 12);
    EXPECT_EQ(pollSeq(), 0u);
    EXPECT_EQ(source.loops(), 1u);
    EXPECT_EQ(source.nsUntilNext(), kMs);
}

TEST_F(ReplayTest, MonotonicModeKeepsSeqAndTimeIncreasingAcrossLoopsAndSeeks)
{
    source.setLoop(true);
    source.setMonotonic(true);
    source.setAsFastAsPossible(true);
    std::vector<Frame> out;
    Frame f;
    for (int i = 0; i < 30 && source.poll(f); ++i)
        out.push_back(f);
    ASSERT_EQ(out.size(), 30u);
    for (std::size_t i = 1; i < out.size(); ++i) {
        EXPECT_GT(out[i].seq, out[i - 1].seq);
        EXPECT_GT(out[i].tNs, out[i - 1].tNs);
    }
    EXPECT_EQ(out[10].seq, 12u);       // the recorded gap is kept
    EXPECT_EQ(out[13].seq, 15u);       // the loop continues at last + 1
    EXPECT_EQ(out[13].ifCodes, makeIfFrame(0).ifCodes);
    ASSERT_TRUE(source.seekIndex(0));  // backward seek: still increasing
    ASSERT_TRUE(source.poll(f));
    EXPECT_EQ(f.seq, out.back().seq + 1);
}

TEST_F(ReplayTest, WaitFrameSleepsOnTheInjectedClockUntilTheFrameIsDue)
{
    Frame f;
    ASSERT_TRUE(source.waitFrame(f, 100 * kMs));
    EXPECT_EQ(f.seq, 0u);
    const std::int64_t before = clock.nowNs();
    ASSERT_TRUE(source.waitFrame(f, 100 * kMs));
    EXPECT_EQ(f.seq, 1u);
    EXPECT_EQ(clock.nowNs() - before, kMs);
    // A timeout shorter than the wait returns without a frame after the timeout.
    const std::int64_t t0 = clock.nowNs();
    EXPECT_FALSE(source.waitFrame(f, kMs / 2));
    EXPECT_EQ(clock.nowNs() - t0, kMs / 2);
    source.pause();
    EXPECT_FALSE(source.waitFrame(f, 30 * kMs));
    ASSERT_NE(source.config(1), nullptr);
    EXPECT_EQ(source.config(2), nullptr);
    EXPECT_EQ(source.nextConfigId(), 1u);
}

TEST(ReplaySourceOpen, DamagedFrameEndsTheReplayWithItsReason)
{
    ScratchDir dir;
    const std::string path = dir.file("d.radrec");
    {
        Recorder rec;
        ASSERT_TRUE(rec.create(path, SessionInfo{}));
        ASSERT_TRUE(rec.addConfig(1, configJson(RadarConfig{}, 1), derivedJson(RadarConfig{})));
        for (std::uint64_t seq = 0; seq < 6; ++seq)
            ASSERT_TRUE(rec.writeFrame(makeIfFrame(seq)));
        ASSERT_TRUE(rec.close());
    }
    SqliteDb db;
    std::string error;
    ASSERT_TRUE(db.open(path, SQLITE_OPEN_READWRITE, error));
    ASSERT_TRUE(db.exec("UPDATE frames SET payload = X'00' WHERE idx = 3", error)) << error;
    db.close();
    ManualClock clock;
    ReplaySource source(&clock);
    ASSERT_TRUE(source.open(path, error)) << error;
    source.setAsFastAsPossible(true);
    source.setLoop(true);
    Frame f;
    std::vector<std::uint64_t> seqs;
    while (source.poll(f))
        seqs.push_back(f.seq);
    EXPECT_EQ(seqs, (std::vector<std::uint64_t>{0, 1, 2}));
    EXPECT_TRUE(source.atEnd()); // an error ends the replay even with loop on
    EXPECT_NE(source.error().find("frame 3 (seq 3) is damaged"), std::string::npos) << source.error();
}

TEST(ReplaySourceOpen, EmptyRecordingAndMissingFileAreRefused)
{
    ScratchDir dir;
    const std::string path = dir.file("empty.radrec");
    Recorder rec;
    ASSERT_TRUE(rec.create(path, SessionInfo{}));
    rec.close();
    ReplaySource source;
    std::string error;
    EXPECT_FALSE(source.open(path, error));
    EXPECT_NE(error.find("holds no frames"), std::string::npos) << error;
    EXPECT_FALSE(source.open(dir.file("missing.radrec"), error));
    EXPECT_NE(error.find("does not exist"), std::string::npos) << error;
    Frame f;
    EXPECT_FALSE(source.poll(f));
}
