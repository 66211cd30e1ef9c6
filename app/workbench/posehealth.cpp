#include "posehealth.h"

#include <algorithm>
#include <chrono>

namespace radar::workbench {

void PoseHealth::note(const Frame &frame, std::int64_t nowMs)
{
    if (!frame.pose.known()) {
        m_newestUnknown = true;
        return;
    }
    m_newestUnknown = false;
    const Pose &p = frame.pose;
    const bool changed = !m_havePose || p.x != m_last.x || p.y != m_last.y || p.headingDeg != m_last.headingDeg
                         || frame.sweeperDeg != m_sweeperDeg || frame.panDeg != m_panDeg;
    if (changed)
        m_changedMs = nowMs;
    m_last = p;
    m_sweeperDeg = frame.sweeperDeg;
    m_panDeg = frame.panDeg;
    m_havePose = true;
}

void PoseHealth::noteServerAge(std::optional<double> ageS, std::int64_t nowMs)
{
    m_serverAgeS = ageS;
    m_serverAnswerMs = nowMs;
    m_haveServerAnswer = true;
}

std::optional<std::int64_t> PoseHealth::serverGivenMs(std::int64_t nowMs) const
{
    if (!m_haveServerAnswer || !m_serverAgeS || nowMs - m_serverAnswerMs > kServerAnswerValidMs)
        return std::nullopt;
    return m_serverAnswerMs - static_cast<std::int64_t>(*m_serverAgeS * 1000.0 + 0.5);
}

PoseHealth::State PoseHealth::state(std::int64_t nowMs) const
{
    if (!m_havePose || m_newestUnknown)
        return State::Unknown;
    return ageMs(nowMs) > kStaleAfterMs ? State::Stale : State::Fresh;
}

std::int64_t PoseHealth::ageMs(std::int64_t nowMs) const
{
    if (!m_havePose)
        return -1;
    // The newer of the two: a pose that changed in the frames is new whatever the server said.
    const std::optional<std::int64_t> given = serverGivenMs(nowMs);
    return nowMs - (given ? std::max(*given, m_changedMs) : m_changedMs);
}

std::int64_t PoseHealth::nowMs()
{
    return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

} // namespace radar::workbench
