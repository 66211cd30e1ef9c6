#pragma once
// One simulated motion axis: moves towards its target at a finite speed; its position is a
// function of time (seconds since the server started).

namespace radar::server {

class MotionAxis {
public:
    MotionAxis(double speed, double min, double max) : m_speed(speed), m_min(min), m_max(max) {}
    double position(double tS) const;
    void moveTo(double target, double tS);
    void place(double position, double tS) { m_from = m_target = position; m_startS = m_finishS = tS; }
    double target() const { return m_target; }
    double finishTime() const { return m_finishS; }
    double min() const { return m_min; }
    double max() const { return m_max; }

private:
    double m_speed;
    double m_min, m_max;
    double m_from = 0, m_target = 0;
    double m_startS = 0, m_finishS = 0;
};

} // namespace radar::server
