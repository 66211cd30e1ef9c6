#include "tracestatistics.h"

#include <algorithm>
#include <cmath>

namespace radar::widgets {
namespace {
// Frames further apart than this (a pause, a reconnect) restart nothing but are not allowed to
// decay the peak hold by more than this much time.
constexpr double kMaxStepS = 1.0;

float toPower(float db) { return std::pow(10.0f, db * 0.1f); }
float toDb(float power) { return 10.0f * std::log10(std::max(power, 1e-30f)); }
} // namespace

double TraceStatistics::averagingWeight(double dtS, double tauS)
{
    if (tauS <= 0)
        return 1.0;
    return 1.0 - std::exp(-std::max(dtS, 0.0) / tauS);
}

void TraceStatistics::reset()
{
    m_frames = 0;
    m_live.clear();
}

void TraceStatistics::resetHolds()
{
    m_peak = m_live;
    m_min = m_live;
}

void TraceStatistics::start(std::span<const float> db, double tS)
{
    m_live.assign(db.begin(), db.end());
    m_averageDb = m_live;
    m_averagePower.resize(m_live.size());
    std::transform(m_live.begin(), m_live.end(), m_averagePower.begin(), toPower);
    m_peak = m_live;
    m_min = m_live;
    m_lastT = tS;
    m_frames = 1;
}

void TraceStatistics::add(std::span<const float> db, double tS)
{
    if (m_frames == 0 || db.size() != m_live.size()) {
        start(db, tS);
        return;
    }
    const double dt = std::clamp(tS - m_lastT, 0.0, kMaxStepS);
    m_lastT = tS;
    ++m_frames;
    std::copy(db.begin(), db.end(), m_live.begin());
    const float w = static_cast<float>(averagingWeight(dt, m_tau));
    const float fall = static_cast<float>(m_decay * dt);
    for (std::size_t i = 0; i < m_live.size(); ++i) {
        const float x = m_live[i];
        m_averagePower[i] += w * (toPower(x) - m_averagePower[i]);
        m_averageDb[i] = toDb(m_averagePower[i]);
        m_peak[i] = std::max(x, m_peak[i] - fall);
        m_min[i] = std::min(x, m_min[i]);
    }
}

} // namespace radar::widgets
