#pragma once
// Plays a recording as if it were a live radar: each frame becomes due at its recorded time
// (scaled by the speed factor), or at once in as-fast-as-possible mode. Pause, seek by index,
// seq or time, and loop. The clock is injectable (ManualClock in tests; the steady clock by
// default). Thread-safe: a server thread may wait for frames while a client seeks or pauses.
//
// Monotonic mode (for serving a recording over the wire, where clients fetch "after seq N"):
// after a loop or a backward seek, emitted seq and t_ns continue from the last emitted values
// instead of jumping back; gaps inside the recording are kept. Off by default: the GUI shows
// the recorded values.
//
// Recorded times are not trusted for pacing: a step back in time, or a gap longer than
// kMaxStepNs (a clock that jumped, a frame stamped 1e18 ns), is replayed as one typical frame
// period, so no timestamp can make the replay wait for years; notice() says so once. In
// monotonic mode the emitted t_ns take the same short step.

#include "framesource.h"
#include "recordingreader.h"
#include "replayclock.h"

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

namespace radar::recording {

class ReplaySource final : public FrameSource {
public:
    // Longer recorded gaps (and any step back in time) are replayed as one frame period.
    static constexpr std::int64_t kMaxStepNs = 10'000'000'000;

    explicit ReplaySource(ReplayClock *clock = nullptr); // nullptr: a steady clock of its own
    ~ReplaySource() override;

    bool open(const std::string &path, std::string &error);
    std::uint64_t frameCount() const;
    const SessionInfo &session() const { return m_reader.session(); }

    // speed > 0 (1 = real time); false and lastError() for anything else.
    bool setSpeed(double speed);
    double speed() const;
    void setAsFastAsPossible(bool on);
    void setLoop(bool on);
    void setMonotonic(bool on);
    void play();
    void pause();
    bool paused() const;

    // Seeks make the target frame due at once; false (nothing changed) when out of range.
    bool seekIndex(std::uint64_t index);
    bool seekSeq(std::uint64_t seq);   // first frame with seq >= seq
    bool seekTime(std::uint64_t tNs);  // first frame with recorded t_ns >= tNs
    std::uint64_t position() const;    // index of the next frame
    std::uint64_t loops() const;       // completed loops
    // config_id of the next frame, so a server backend can switch to the recorded configuration
    // (config(id)->json through core's fromJson) before serving it; nullopt at the end.
    std::optional<std::uint32_t> nextConfigId() const;
    // ns until the next frame is due (0: now); nullopt when paused or ended.
    std::optional<std::int64_t> nsUntilNext();

    bool poll(Frame &frame) override;
    bool waitFrame(Frame &frame, std::int64_t timeoutNs) override;
    bool atEnd() const override;
    std::string error() const override;
    const ConfigRecord *config(std::uint32_t configId) const override;
    std::string lastError() const;
    // Why the replay's pace differs from the recorded times (the first shortened step, by frame
    // index and seq); empty when it does not. shortenedSteps() counts every such step.
    std::string notice() const;
    std::uint64_t shortenedSteps() const;
    std::int64_t framePeriodNs() const;  // the step a shortened gap or a loop takes, at speed 1

private:
    bool fetchLocked(bool startsTimeline = false); // m_next := the cursor's next frame (or the end)
    bool wrapLocked();           // loop back to the first frame
    std::int64_t dueLocked() const;
    std::int64_t recPosLocked(std::int64_t now) const;
    void anchorLocked(std::int64_t wallNs, std::int64_t recNs);
    bool seekLocked(std::uint64_t index);
    void emitLocked(Frame &frame);
    void estimatePeriodLocked();
    void startTimelineLocked(const Frame &first);
    void stepTimelineLocked(const Frame &next);

    mutable std::mutex m_mutex;
    std::unique_ptr<ReplayClock> m_ownClock;
    ReplayClock *m_clock;
    RecordingReader m_reader;
    FrameCursor m_cursor;
    std::optional<Frame> m_next;  // frame at m_index, prefetched
    std::uint64_t m_index = 0;
    double m_speed = 1.0;
    bool m_fast = false, m_loop = false, m_monotonic = false, m_paused = false, m_ended = false;
    // Pacing runs on a replay timeline, not on recorded t_ns: m_nextRec is where m_next sits on
    // it, reached from the frame before by the recorded step (clamped, see kMaxStepNs). It
    // restarts at 0 at every seek and loop, so it stays far from overflow whatever t_ns hold.
    std::int64_t m_nextRec = 0;
    std::uint64_t m_fetchedT = 0;  // recorded t_ns of m_next
    std::int64_t m_nextStep = -1;  // shortened step into m_next, -1 when the recorded one holds
    std::int64_t m_anchorWall = 0;
    std::int64_t m_anchorRec = 0;  // timeline position that corresponds to m_anchorWall
    std::int64_t m_pausedRec = 0;
    std::uint64_t m_loops = 0;
    // Added modulo 2^64 to what is emitted in monotonic mode: well defined for any recorded value.
    std::uint64_t m_seqOffset = 0, m_timeOffset = 0;
    std::optional<std::uint64_t> m_lastSeq, m_lastT;  // last emitted (after offsets)
    bool m_discontinuity = false;  // the next frame follows a loop or seek
    std::int64_t m_lastDue = 0;    // when the last emitted frame was due
    std::int64_t m_periodNs = 0;   // typical frame spacing, for the step across a loop
    std::uint64_t m_shortened = 0;
    std::string m_error, m_lastError, m_notice;
};

} // namespace radar::recording
