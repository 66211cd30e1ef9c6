#include "posehealth.h"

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

PoseHealth::State PoseHealth::state(std::int64_t nowMs) const
{
    if (!m_havePose || m_newestUnknown)
        return State::Unknown;
    return nowMs - m_changedMs > kStaleAfterMs ? State::Stale : State::Fresh;
}

std::int64_t PoseHealth::ageMs(std::int64_t nowMs) const
{
    return m_havePose ? nowMs - m_changedMs : -1;
}

std::int64_t PoseHealth::nowMs()
{
    return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

} // namespace radar::workbench
