#include "motionaxis.h"

#include <algorithm>
#include <cmath>

namespace radar::server {

double MotionAxis::position(double tS) const
{
    if (tS >= m_finishS || m_finishS <= m_startS)
        return m_target;
    if (tS <= m_startS)
        return m_from;
    double f = (tS - m_startS) / (m_finishS - m_startS);
    return m_from + (m_target - m_from) * f;
}

void MotionAxis::moveTo(double target, double tS)
{
    m_from = position(tS);
    m_target = std::clamp(target, m_min, m_max);
    m_startS = tS;
    m_finishS = tS + std::fabs(m_target - m_from) / m_speed;
}

} // namespace radar::server
