#pragma once
// Whether the frames' poses can be trusted for mapping, as the map dock shows it:
//   Unknown - no frame had a usable pose yet, or the newest frame's pose is unknown (NaN);
//   Fresh   - the pose changed within the last 0.5 s;
//   Stale   - it did not: the server stamps the last POSE it got on every frame, so a repeated
//             pose is no sign that the localisation still runs (nor a stream that stopped).
// Where the server says how old its pose is (POSE:AGE?, noteServerAge), "changed" means "was
// given": a parked robot whose localisation repeats its pose stays fresh. Without an answer for
// a second (an older server), the pose health watches the pose change as above.
// Time is given by the caller (milliseconds of a monotonic clock), so tests can step it.

#include "frame.h"

#include <cstdint>
#include <optional>

namespace radar::workbench {

class PoseHealth {
public:
    enum class State { Unknown, Fresh, Stale };
    static constexpr std::int64_t kStaleAfterMs = 500;
    static constexpr std::int64_t kServerAnswerValidMs = 1000;

    void note(const Frame &frame, std::int64_t nowMs);
    // The server's POSE:AGE? answer (seconds; nothing for NAN) received at nowMs.
    void noteServerAge(std::optional<double> ageS, std::int64_t nowMs);
    State state(std::int64_t nowMs) const;
    // Milliseconds since the pose last changed; -1 before the first usable pose.
    std::int64_t ageMs(std::int64_t nowMs) const;
    const Pose &lastPose() const { return m_last; }
    float lastSweeperDeg() const { return m_sweeperDeg; }
    float lastPanDeg() const { return m_panDeg; }
    void reset() { *this = PoseHealth(); }

    static std::int64_t nowMs(); // steady clock

private:
    Pose m_last;
    float m_sweeperDeg = 0, m_panDeg = 0;
    bool m_havePose = false;
    bool m_newestUnknown = false;
    std::int64_t m_changedMs = 0;
    std::optional<double> m_serverAgeS;
    std::int64_t m_serverAnswerMs = 0;
    bool m_haveServerAnswer = false;
    // The time the pose was last given by the server's word, while its answer is recent.
    std::optional<std::int64_t> serverGivenMs(std::int64_t nowMs) const;
};

} // namespace radar::workbench
