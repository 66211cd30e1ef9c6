#include "replaysource.h"

#include "numbertext.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace radar::recording {
namespace {
constexpr std::int64_t kWaitSliceNs = 20'000'000; // control calls take effect within 20 ms
constexpr std::int64_t kSingleFramePeriodNs = 100'000'000;
constexpr int kPeriodSampleFrames = 65; // the median step of the first frames when the mean is off

std::string seconds(std::uint64_t ns)
{
    char text[48];
    std::snprintf(text, sizeof text, "%.6g s", static_cast<double>(ns) / 1e9);
    return text;
}
} // namespace

ReplaySource::ReplaySource(ReplayClock *clock)
    : m_ownClock(clock ? nullptr : std::make_unique<SteadyReplayClock>()), m_clock(clock ? clock : m_ownClock.get())
{
}

ReplaySource::~ReplaySource() = default;

bool ReplaySource::open(const std::string &path, std::string &error)
{
    std::lock_guard lock(m_mutex);
    if (!m_reader.open(path, error))
        return false;
    const std::uint64_t n = m_reader.frameCount();
    if (n == 0) {
        error = path + " holds no frames; there is nothing to replay";
        m_reader.close();
        return false;
    }
    estimatePeriodLocked();
    m_loops = 0;
    m_shortened = 0;
    m_notice.clear();
    m_seqOffset = m_timeOffset = 0;
    m_lastSeq.reset();
    m_lastT.reset();
    m_error.clear();
    if (seekLocked(0))
        return true;
    error = path + " cannot be replayed: " +
            (m_lastError.empty() ? std::string("its first frame cannot be read") : m_lastError);
    return false;
}

// The typical frame spacing: the mean over the whole recording, unless a time jump makes it
// meaningless (then the median step of the first frames), 100 ms for a single frame.
void ReplaySource::estimatePeriodLocked()
{
    const std::uint64_t n = m_reader.frameCount();
    const std::uint64_t first = m_reader.firstTimeNs(), last = m_reader.lastTimeNs();
    m_periodNs = kSingleFramePeriodNs;
    if (n < 2)
        return;
    if (last >= first && (last - first) / (n - 1) <= static_cast<std::uint64_t>(kMaxStepNs)) {
        m_periodNs = std::max<std::int64_t>(static_cast<std::int64_t>((last - first) / (n - 1)), 1);
        return;
    }
    std::vector<std::int64_t> steps;
    FrameCursor cursor = m_reader.cursor(0);
    Frame frame;
    std::string error;
    std::optional<std::uint64_t> previous;
    for (int i = 0; i < kPeriodSampleFrames && cursor.next(frame, error); ++i) {
        if (previous && frame.tNs > *previous && frame.tNs - *previous <= static_cast<std::uint64_t>(kMaxStepNs))
            steps.push_back(static_cast<std::int64_t>(frame.tNs - *previous));
        previous = frame.tNs;
    }
    if (steps.empty())
        return;
    std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
    m_periodNs = steps[steps.size() / 2];
}

void ReplaySource::startTimelineLocked(const Frame &first)
{
    m_nextRec = 0;
    m_fetchedT = first.tNs;
    m_nextStep = -1;
}

// Unsigned arithmetic: any two recorded values give a defined step, even across 2^63.
void ReplaySource::stepTimelineLocked(const Frame &next)
{
    const std::uint64_t previous = m_fetchedT;
    m_fetchedT = next.tNs;
    if (next.tNs >= previous && next.tNs - previous <= static_cast<std::uint64_t>(kMaxStepNs)) {
        m_nextRec += static_cast<std::int64_t>(next.tNs - previous);
        m_nextStep = -1;
        return;
    }
    m_nextStep = m_periodNs;
    m_nextRec += m_periodNs;
    if (m_shortened++ == 0) {
        const bool back = next.tNs < previous;
        m_notice = "replay: frame " + std::to_string(m_cursor.index() - 1) + " (seq " + std::to_string(next.seq) +
                   ") is stamped " + seconds(back ? previous - next.tNs : next.tNs - previous) +
                   (back ? " before" : " after") + " the frame before it; it is replayed " + seconds(
                       static_cast<std::uint64_t>(m_periodNs)) +
                   " after it instead (recorded steps back in time or longer than " +
                   seconds(static_cast<std::uint64_t>(kMaxStepNs)) + " are shortened to one frame period)";
    }
}

std::uint64_t ReplaySource::frameCount() const
{
    std::lock_guard lock(m_mutex);
    return m_reader.frameCount();
}

std::int64_t ReplaySource::recPosLocked(std::int64_t now) const
{
    if (m_paused)
        return m_pausedRec;
    return m_anchorRec + static_cast<std::int64_t>(std::llround(static_cast<double>(now - m_anchorWall) * m_speed));
}

void ReplaySource::anchorLocked(std::int64_t wallNs, std::int64_t recNs)
{
    m_anchorWall = wallNs;
    m_anchorRec = recNs;
    m_pausedRec = recNs;
}

bool ReplaySource::setSpeed(double speed)
{
    std::lock_guard lock(m_mutex);
    if (!(speed > 0) || !std::isfinite(speed)) {
        m_lastError = "replay speed " + numberText(speed) + " is not allowed (a factor > 0; 1 = real time)"; // C locale
        return false;
    }
    const std::int64_t now = m_clock->nowNs();
    anchorLocked(now, recPosLocked(now)); // the frames already due stay due
    m_speed = speed;
    return true;
}

double ReplaySource::speed() const
{
    std::lock_guard lock(m_mutex);
    return m_speed;
}

void ReplaySource::setAsFastAsPossible(bool on)
{
    std::lock_guard lock(m_mutex);
    if (m_fast && !on && m_next) // resume real-time pacing from the next frame
        anchorLocked(m_clock->nowNs(), m_nextRec);
    m_fast = on;
}

void ReplaySource::setLoop(bool on)
{
    std::lock_guard lock(m_mutex);
    m_loop = on;
    if (on && m_ended && m_error.empty() && m_reader.isOpen())
        wrapLocked();
}

void ReplaySource::setMonotonic(bool on)
{
    std::lock_guard lock(m_mutex);
    m_monotonic = on;
}

void ReplaySource::play()
{
    std::lock_guard lock(m_mutex);
    if (!m_paused)
        return;
    m_paused = false;
    anchorLocked(m_clock->nowNs(), m_pausedRec);
}

void ReplaySource::pause()
{
    std::lock_guard lock(m_mutex);
    if (m_paused)
        return;
    m_pausedRec = recPosLocked(m_clock->nowNs());
    m_paused = true;
}

bool ReplaySource::paused() const
{
    std::lock_guard lock(m_mutex);
    return m_paused;
}

bool ReplaySource::seekLocked(std::uint64_t index)
{
    if (!m_reader.isOpen()) {
        m_lastError = "no recording is open";
        return false;
    }
    if (index >= m_reader.frameCount()) {
        m_lastError = "frame index " + std::to_string(index) + " is outside the recording (0 to " +
                      std::to_string(m_reader.frameCount()) + " exclusive)";
        return false;
    }
    m_cursor = m_reader.cursor(index);
    m_index = index;
    m_lastDue = m_clock->nowNs();
    m_next.reset();
    m_ended = false;
    m_discontinuity = m_lastSeq.has_value();
    if (!fetchLocked(true))
        return false;
    anchorLocked(m_clock->nowNs(), m_nextRec);
    return true;
}

bool ReplaySource::seekIndex(std::uint64_t index)
{
    std::lock_guard lock(m_mutex);
    return seekLocked(index);
}

bool ReplaySource::seekSeq(std::uint64_t seq)
{
    std::lock_guard lock(m_mutex);
    const auto index = m_reader.indexOfSeq(seq);
    if (!index) {
        m_lastError = "the recording has no frame with seq " + std::to_string(seq) + " or later";
        return false;
    }
    return seekLocked(*index);
}

bool ReplaySource::seekTime(std::uint64_t tNs)
{
    std::lock_guard lock(m_mutex);
    const auto index = m_reader.indexAtTime(tNs);
    if (!index) {
        m_lastError = "the recording has no frame at or after t_ns " + std::to_string(tNs) + " (it ends at " +
                      std::to_string(m_reader.lastTimeNs()) + ")";
        return false;
    }
    return seekLocked(*index);
}

bool ReplaySource::fetchLocked(bool startsTimeline)
{
    Frame frame;
    std::string error;
    if (m_cursor.next(frame, error)) {
        m_index = m_cursor.index() - 1;
        if (startsTimeline)
            startTimelineLocked(frame);
        else
            stepTimelineLocked(frame);
        m_next = std::move(frame);
        return true;
    }
    m_next.reset();
    if (!error.empty()) {
        m_error = "replay stopped: " + error;
        m_lastError = m_error;
        m_ended = true;
        return false;
    }
    if (m_loop)
        return wrapLocked();
    m_ended = true;
    return false;
}

bool ReplaySource::wrapLocked()
{
    // The first frame of the next loop comes one frame period after the last one, as if the
    // recording went on.
    const std::int64_t lastDue = m_ended ? m_clock->nowNs() : m_lastDue;
    ++m_loops;
    m_cursor = m_reader.cursor(0);
    m_ended = false;
    m_discontinuity = true;
    Frame frame;
    std::string error;
    if (!m_cursor.next(frame, error)) {
        m_error = "replay stopped: " + (error.empty() ? std::string("the recording has no frames") : error);
        m_ended = true;
        return false;
    }
    m_index = 0;
    startTimelineLocked(frame);
    m_next = std::move(frame);
    anchorLocked(lastDue + static_cast<std::int64_t>(static_cast<double>(m_periodNs) / m_speed), m_nextRec);
    return true;
}

std::int64_t ReplaySource::dueLocked() const
{
    if (!m_next)
        return m_clock->nowNs();
    const std::int64_t ahead = m_nextRec - m_anchorRec;
    if (m_speed == 1.0)
        return m_anchorWall + ahead;
    return m_anchorWall + static_cast<std::int64_t>(std::ceil(static_cast<double>(ahead) / m_speed));
}

std::optional<std::int64_t> ReplaySource::nsUntilNext()
{
    std::lock_guard lock(m_mutex);
    if (m_paused || m_ended || !m_next)
        return std::nullopt;
    if (m_fast)
        return 0;
    return std::max<std::int64_t>(0, dueLocked() - m_clock->nowNs());
}

void ReplaySource::emitLocked(Frame &frame)
{
    frame = std::move(*m_next);
    m_next.reset();
    if (m_monotonic) {
        if (m_discontinuity && m_lastSeq) {
            m_seqOffset = *m_lastSeq + 1 - frame.seq;
            m_timeOffset = *m_lastT + static_cast<std::uint64_t>(m_periodNs) - frame.tNs;
        } else if (m_nextStep >= 0 && m_lastT) { // a shortened step: the wire sees it too
            m_timeOffset = *m_lastT + static_cast<std::uint64_t>(m_nextStep) - frame.tNs;
        }
        frame.seq += m_seqOffset;
        frame.tNs += m_timeOffset;
    }
    m_discontinuity = false;
    m_lastSeq = frame.seq;
    m_lastT = frame.tNs;
}

bool ReplaySource::poll(Frame &frame)
{
    std::lock_guard lock(m_mutex);
    if (m_paused || m_ended || !m_next)
        return false;
    if (!m_fast && dueLocked() > m_clock->nowNs())
        return false;
    const std::int64_t due = m_fast ? m_clock->nowNs() : dueLocked();
    m_lastDue = due;
    emitLocked(frame);
    ++m_index;
    if (fetchLocked() && m_fast)
        anchorLocked(due, m_nextRec);
    return true;
}

bool ReplaySource::waitFrame(Frame &frame, std::int64_t timeoutNs)
{
    const std::int64_t deadline = m_clock->nowNs() + timeoutNs;
    while (true) {
        if (poll(frame))
            return true;
        const std::int64_t now = m_clock->nowNs();
        if (now >= deadline || atEnd())
            return false;
        const auto wait = nsUntilNext();
        std::int64_t sleep = std::min(deadline - now, kWaitSliceNs);
        if (wait)
            sleep = std::min(sleep, *wait);
        m_clock->sleepForNs(std::max<std::int64_t>(sleep, 1));
    }
}

bool ReplaySource::atEnd() const
{
    std::lock_guard lock(m_mutex);
    return m_ended;
}

std::string ReplaySource::error() const
{
    std::lock_guard lock(m_mutex);
    return m_error;
}

std::string ReplaySource::lastError() const
{
    std::lock_guard lock(m_mutex);
    return m_lastError;
}

const ConfigRecord *ReplaySource::config(std::uint32_t configId) const
{
    std::lock_guard lock(m_mutex);
    return m_reader.config(configId);
}

std::string ReplaySource::notice() const
{
    std::lock_guard lock(m_mutex);
    return m_notice;
}

std::uint64_t ReplaySource::shortenedSteps() const
{
    std::lock_guard lock(m_mutex);
    return m_shortened;
}

std::int64_t ReplaySource::framePeriodNs() const
{
    std::lock_guard lock(m_mutex);
    return m_periodNs;
}

std::optional<std::uint32_t> ReplaySource::nextConfigId() const
{
    std::lock_guard lock(m_mutex);
    if (!m_next)
        return std::nullopt;
    return m_next->configId;
}

std::uint64_t ReplaySource::position() const
{
    std::lock_guard lock(m_mutex);
    return m_index;
}

std::uint64_t ReplaySource::loops() const
{
    std::lock_guard lock(m_mutex);
    return m_loops;
}

} // namespace radar::recording
