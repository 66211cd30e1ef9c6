// Recorded timestamps do not control the replay's pace beyond reason: a frame stamped 1e18 ns
// (31 years after the others, or 22 years before), or beyond 2^63, is replayed one frame period
// after the frame before it, with its reason given once. With a manual clock: no sleeping, and
// the bound on the clock's advance is exact.

#include "recordingtestutil.h"

#include "manualclock.h"
#include "recorder.h"
#include "replaysource.h"

using namespace radar;
using namespace radar::recording;
using namespace radar::recording::test;

namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr std::uint64_t kJump = 1'000'000'000'000'000'000ULL; // 1e18 ns

// Ten frames 1 ms apart from `start`; frame 5 stamped `odd` instead.
std::string writeRecording(const ScratchDir &dir, const std::string &name, std::uint64_t start, std::uint64_t odd)
{
    const std::string path = dir.file(name);
    Recorder rec;
    EXPECT_TRUE(rec.create(path, SessionInfo{})) << rec.lastError();
    EXPECT_TRUE(rec.addConfig(1, configJson(RadarConfig{}, 1), derivedJson(RadarConfig{})));
    for (std::uint64_t seq = 0; seq < 10; ++seq) {
        Frame f = makeIfFrame(seq, 1, 16);
        f.tNs = seq == 5 ? odd : start + seq * 1'000'000ULL;
        EXPECT_TRUE(rec.writeFrame(f)) << rec.lastError();
    }
    EXPECT_TRUE(rec.close());
    return path;
}

// Polls in 1 ms clock steps until `want` frames came or `limitNs` of clock passed.
std::vector<Frame> play(ReplaySource &source, ManualClock &clock, std::size_t want, std::int64_t limitNs)
{
    std::vector<Frame> out;
    const std::int64_t start = clock.nowNs();
    Frame f;
    while (out.size() < want && clock.nowNs() - start <= limitNs) {
        while (out.size() < want && source.poll(f))
            out.push_back(f);
        clock.advance(kMs);
    }
    return out;
}

struct Case {
    const char *name;
    std::uint64_t start, odd;
};

const Case kCases[] = {
    {"forward", 1'000'000'000ULL, kJump},                       // 1e18 after frames near 1 s
    {"backward", 1'700'000'000'000'000'000ULL, kJump},          // 1e18 before frames of 2023
    {"beyond 2^63", 1'700'000'000'000'000'000ULL, ~0ULL - 5},   // stored as a negative INTEGER
};

} // namespace

TEST(ReplayTimeJump, EveryFrameComesWithinOneFramePeriodOfAJump)
{
    for (const Case &c : kCases) {
        SCOPED_TRACE(c.name);
        ScratchDir dir;
        const std::string path = writeRecording(dir, "jump.radrec", c.start, c.odd);
        ManualClock clock(5 * kMs);
        ReplaySource source(&clock);
        std::string error;
        ASSERT_TRUE(source.open(path, error)) << error;
        EXPECT_EQ(source.framePeriodNs(), kMs); // the typical step, not the jump spread over the file
        // Nine recorded steps of 1 ms, two of them shortened to one period: 9 ms in all.
        const auto frames = play(source, clock, 10, 100 * kMs);
        ASSERT_EQ(frames.size(), 10u) << "the replay stalled after seq " << (frames.empty() ? -1 : int(frames.back().seq));
        EXPECT_LE(clock.nowNs() - 5 * kMs, 10 * kMs);
        for (std::uint64_t i = 0; i < 10; ++i) {
            EXPECT_EQ(frames[i].seq, i);
            EXPECT_EQ(frames[i].tNs, i == 5 ? c.odd : c.start + i * 1'000'000ULL); // recorded values shown as they are
        }
        EXPECT_EQ(source.shortenedSteps(), 2u); // into frame 5 and out of it
        EXPECT_NE(source.notice().find("frame 5 (seq 5) is stamped"), std::string::npos) << source.notice();
        EXPECT_NE(source.notice().find("shortened"), std::string::npos) << source.notice();
    }
}

// Looping a recording with a jump: the step across the wrap is the typical period, not the
// jump spread over the file (which made the second pass wait years).
TEST(ReplayTimeJump, LoopsKeepComing)
{
    for (const Case &c : kCases) {
        SCOPED_TRACE(c.name);
        ScratchDir dir;
        const std::string path = writeRecording(dir, "loop.radrec", c.start, c.odd);
        ManualClock clock;
        ReplaySource source(&clock);
        std::string error;
        ASSERT_TRUE(source.open(path, error)) << error;
        source.setLoop(true);
        const auto frames = play(source, clock, 30, 100 * kMs);
        EXPECT_EQ(frames.size(), 30u);
        EXPECT_EQ(source.loops(), 3u); // the 30th frame ends the third pass
    }
}

// Served over the wire (monotonic): emitted t_ns keep increasing by at most the bound, so a
// client never sees time run backwards or leap decades.
TEST(ReplayTimeJump, MonotonicTimesTakeTheShortStepToo)
{
    for (const Case &c : kCases) {
        SCOPED_TRACE(c.name);
        ScratchDir dir;
        const std::string path = writeRecording(dir, "mono.radrec", c.start, c.odd);
        ManualClock clock;
        ReplaySource source(&clock);
        std::string error;
        ASSERT_TRUE(source.open(path, error)) << error;
        source.setLoop(true);
        source.setMonotonic(true);
        const auto frames = play(source, clock, 25, 100 * kMs);
        ASSERT_EQ(frames.size(), 25u);
        for (std::size_t i = 1; i < frames.size(); ++i) {
            EXPECT_EQ(frames[i].seq, frames[i - 1].seq + 1) << i;
            ASSERT_GT(frames[i].tNs, frames[i - 1].tNs) << i;
            EXPECT_LE(frames[i].tNs - frames[i - 1].tNs, static_cast<std::uint64_t>(kMs)) << i;
        }
    }
}

// Paced at speed 1 after a jump, the remaining frames keep their recorded 1 ms spacing.
TEST(ReplayTimeJump, PacingResumesAfterTheShortenedStep)
{
    ScratchDir dir;
    const std::string path = writeRecording(dir, "pace.radrec", 1'000'000'000ULL, kJump);
    ManualClock clock;
    ReplaySource source(&clock);
    std::string error;
    ASSERT_TRUE(source.open(path, error)) << error;
    Frame f;
    for (std::uint64_t seq = 0; seq < 5; ++seq) {
        clock.advance(*source.nsUntilNext());
        ASSERT_TRUE(source.poll(f));
        EXPECT_EQ(f.seq, seq);
    }
    EXPECT_EQ(source.nsUntilNext(), kMs); // into the jumped frame: one period, not 31 years
    clock.advance(kMs);
    ASSERT_TRUE(source.poll(f));
    EXPECT_EQ(f.seq, 5u);
    EXPECT_EQ(source.nsUntilNext(), kMs); // and out of it
    clock.advance(kMs);
    ASSERT_TRUE(source.poll(f));
    EXPECT_EQ(f.seq, 6u);
    EXPECT_EQ(source.nsUntilNext(), kMs); // recorded spacing again
}
