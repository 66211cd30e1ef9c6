#include "motiondevices.h"

#include <algorithm>
#include <cmath>

namespace radar::server {

MotionDevices::MotionDevices()
    : m_pan(kPanTiltSpeedDegS, -180.0, 180.0), m_tilt(kPanTiltSpeedDegS, -90.0, 90.0), m_sweeper(kSweeperSpeedDegS, -180.0, 180.0),
      m_stage(kStageSpeedMS, 0.0, 2.0)
{
}

MotionAxis &MotionDevices::axis(Axis a)
{
    switch (a) {
    case Axis::Pan: return m_pan;
    case Axis::Tilt: return m_tilt;
    case Axis::Sweeper: return m_sweeper;
    case Axis::Stage: break;
    }
    return m_stage;
}

const MotionAxis &MotionDevices::axis(Axis a) const
{
    return const_cast<MotionDevices *>(this)->axis(a);
}

void MotionDevices::moveTo(Axis a, double target, double tS)
{
    std::lock_guard lock(m_mutex);
    if (a == Axis::Sweeper)
        m_scan.reset();
    axis(a).moveTo(target, tS);
}

double MotionDevices::target(Axis a) const
{
    std::lock_guard lock(m_mutex);
    return axis(a).target();
}

void MotionDevices::limits(Axis a, double &min, double &max) const
{
    min = axis(a).min();
    max = axis(a).max();
}

void MotionDevices::startScan(double amplitudeDeg, double periodS, double tS)
{
    std::lock_guard lock(m_mutex);
    m_scan = Scan{amplitudeDeg, periodS, tS};
}

void MotionDevices::stopScan(double tS)
{
    std::lock_guard lock(m_mutex);
    if (!m_scan)
        return;
    double angle = m_scan->amplitudeDeg * std::sin(2.0 * M_PI * (tS - m_scan->startS) / m_scan->periodS);
    m_scan.reset();
    m_sweeper.place(angle, tS); // stays where the scan left it
}

bool MotionDevices::scanning() const
{
    std::lock_guard lock(m_mutex);
    return m_scan.has_value();
}

MotionSnapshot MotionDevices::snapshot(double tS) const
{
    std::lock_guard lock(m_mutex);
    MotionSnapshot s;
    s.panDeg = m_pan.position(tS);
    s.tiltDeg = m_tilt.position(tS);
    s.stageM = m_stage.position(tS);
    if (m_scan)
        s.sweeperDeg = m_scan->amplitudeDeg * std::sin(2.0 * M_PI * (tS - m_scan->startS) / m_scan->periodS);
    else
        s.sweeperDeg = m_sweeper.position(tS);
    return s;
}

double MotionDevices::finishTime() const
{
    std::lock_guard lock(m_mutex);
    return std::max({m_pan.finishTime(), m_tilt.finishTime(), m_stage.finishTime(), m_scan ? 0.0 : m_sweeper.finishTime()});
}

void MotionDevices::reset(double tS)
{
    std::lock_guard lock(m_mutex);
    m_scan.reset();
    for (Axis a : {Axis::Pan, Axis::Tilt, Axis::Sweeper, Axis::Stage})
        axis(a).moveTo(0.0, tS);
}

} // namespace radar::server
