// Gap accounting when the recorder is starved: a producer fills a ring of recent frames the
// way the server does (protocol.md: FETCh returns the oldest frame still held after a seq); a
// consumer that stalls loses the overwritten frames. Every produced seq must end up either
// recorded or inside exactly one gap, and the recorder's count must match the ring's losses.

#include "recordingtestutil.h"

#include "framewriterqueue.h"
#include "recorder.h"
#include "recordingreader.h"

#include <deque>
#include <random>
#include <set>

using namespace radar;
using namespace radar::recording;
using namespace radar::recording::test;

namespace {

class Ring {
public:
    explicit Ring(std::size_t capacity) : m_capacity(capacity) {}
    void produce()
    {
        m_frames.push_back(m_next++);
        if (m_frames.size() > m_capacity)
            m_frames.pop_front();
    }
    // FETCh:IF? <after>: the oldest held seq greater than `after`.
    std::optional<std::uint64_t> fetchAfter(std::optional<std::uint64_t> after) const
    {
        for (std::uint64_t seq : m_frames)
            if (!after || seq > *after)
                return seq;
        return std::nullopt;
    }
    std::uint64_t produced() const { return m_next; }

private:
    std::size_t m_capacity;
    std::deque<std::uint64_t> m_frames;
    std::uint64_t m_next = 0;
};

} // namespace

TEST(RecordingGaps, StarvedRecorderAccountsForEveryMissedFrame)
{
    ScratchDir dir;
    const std::string path = dir.file("starved.radrec");
    Recorder rec;
    ASSERT_TRUE(rec.create(path, SessionInfo{}));
    ASSERT_TRUE(rec.addConfig(1, configJson(RadarConfig{}, 1), derivedJson(RadarConfig{})));

    Ring ring(16);
    std::mt19937 rng(3);
    std::optional<std::uint64_t> last;
    std::set<std::uint64_t> fetched;
    for (int step = 0; step < 400; ++step) {
        // Producer: 1 to 6 frames per step, now and then a burst of 40 (the consumer stalls).
        const int produce = step % 37 == 36 ? 40 : 1 + static_cast<int>(rng() % 6);
        for (int i = 0; i < produce; ++i)
            ring.produce();
        for (int i = 0; i < 4; ++i) { // consumer: at most 4 fetches per step
            const auto seq = ring.fetchAfter(last);
            if (!seq)
                break;
            ASSERT_TRUE(rec.writeFrame(makeIfFrame(*seq))) << rec.lastError();
            fetched.insert(*seq);
            last = seq;
        }
    }
    ASSERT_TRUE(rec.close());
    ASSERT_TRUE(last.has_value());
    const std::uint64_t span = *last + 1; // seq 0 .. last were produced before the last fetch
    ASSERT_LT(fetched.size(), span) << "the consumer was never starved: the test proves nothing";
    EXPECT_EQ(rec.framesWritten(), fetched.size());
    EXPECT_EQ(rec.framesMissed(), span - fetched.size());

    RecordingReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(path, error)) << error;
    std::vector<GapRecord> gaps;
    ASSERT_TRUE(reader.gaps(gaps, error));
    EXPECT_EQ(gaps.size(), rec.gapCount());
    // Recorded frames and gaps tile 0..last exactly once.
    std::vector<int> covered(span, 0);
    FrameCursor cursor = reader.cursor();
    Frame f;
    while (cursor.next(f, error))
        ++covered[f.seq];
    for (const GapRecord &g : gaps) {
        EXPECT_LE(g.firstSeq, g.lastSeq);
        for (std::uint64_t s = g.firstSeq; s <= g.lastSeq; ++s)
            ++covered[s];
    }
    for (std::uint64_t s = 0; s < span; ++s)
        ASSERT_EQ(covered[s], 1) << "seq " << s;
}

// The writer queue between network and disk: every pushed frame is either written or counted
// as dropped, dropped frames inside the recording show as gaps, and a failed recorder makes
// push() refuse with the recorder's reason.
TEST(RecordingGaps, WriterQueueAccountsForEveryFrameItIsHanded)
{
    ScratchDir dir;
    Recorder rec;
    ASSERT_TRUE(rec.create(dir.file("q.radrec"), SessionInfo{}));
    ASSERT_TRUE(rec.addConfig(1, configJson(RadarConfig{}, 1), derivedJson(RadarConfig{})));
    std::uint64_t pushed = 0;
    {
        // Room for about 8 frames: some frames of a fast burst are dropped.
        FrameWriterQueue queue(rec, 8 * FrameWriterQueue::frameBytes(makeIfFrame(0)));
        for (std::uint64_t seq = 0; seq < 3000; ++seq, ++pushed)
            ASSERT_TRUE(queue.push(makeIfFrame(seq)));
        ASSERT_TRUE(queue.finish());
        EXPECT_EQ(rec.framesWritten() + queue.dropped(), pushed);
        EXPECT_EQ(rec.framesMissed(), queue.dropped()); // inside the recording or at its end
        EXPECT_EQ(queue.queued(), 0u);
        EXPECT_FALSE(queue.push(makeIfFrame(5000))); // finished: refuses
    }
    ASSERT_TRUE(rec.close());
    RecordingReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(dir.file("q.radrec"), error));
    EXPECT_EQ(reader.frameCount(), rec.framesWritten());

    Recorder full;
    RecorderOptions options;
    options.maxPageCount = 40;
    options.commitFrames = 10;
    ASSERT_TRUE(full.create(dir.file("full.radrec"), SessionInfo{}, options));
    ASSERT_TRUE(full.addConfig(1, configJson(RadarConfig{}, 1), derivedJson(RadarConfig{})));
    FrameWriterQueue queue(full, 1u << 20);
    bool refused = false;
    for (std::uint64_t seq = 0; seq < 100000 && !refused; ++seq)
        refused = !queue.push(makeIfFrame(seq));
    queue.finish();
    EXPECT_TRUE(queue.failed());
    EXPECT_NE(queue.error().find("disk is full"), std::string::npos) << queue.error();
}
