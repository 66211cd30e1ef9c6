#pragma once
// The simulated motion devices: pan-tilt unit, sweeper platform and linear stage. Each axis
// moves towards its target at a finite speed, so a new position is reached some time after the
// command and *OPC? has something to wait for. Positions are functions of time (seconds since
// the server started); the class is thread-safe.

#include "motionaxis.h"

#include <mutex>
#include <optional>

namespace radar::server {

struct MotionSnapshot {
    double panDeg = 0, tiltDeg = 0, sweeperDeg = 0, stageM = 0;
};

class MotionDevices {
public:
    static constexpr double kPanTiltSpeedDegS = 60.0;
    static constexpr double kSweeperSpeedDegS = 120.0;
    static constexpr double kStageSpeedMS = 0.25;

    MotionDevices();
    enum class Axis { Pan, Tilt, Sweeper, Stage };
    // Out-of-range targets are refused by the caller using limits().
    void moveTo(Axis axis, double target, double tS);
    double target(Axis axis) const;
    void limits(Axis axis, double &min, double &max) const;
    void startScan(double amplitudeDeg, double periodS, double tS);
    void stopScan(double tS);
    bool scanning() const;
    MotionSnapshot snapshot(double tS) const;
    // When every commanded move has finished (a running scan does not count).
    double finishTime() const;
    void reset(double tS);

private:
    MotionAxis &axis(Axis a);
    const MotionAxis &axis(Axis a) const;

    mutable std::mutex m_mutex;
    MotionAxis m_pan, m_tilt, m_sweeper, m_stage;
    struct Scan {
        double amplitudeDeg, periodS, startS;
    };
    std::optional<Scan> m_scan;
};

} // namespace radar::server
