#pragma once
// A drive along the scene's trajectory: waypoints interpolated linearly in time, heading too,
// in the numbers given (0 to 540 turns one and a half times counter-clockwise); before the first
// waypoint the robot waits at it, after the last it stays there.

#include "scene.h"

namespace radar::sim {

struct RobotPose {
    double x = 0, y = 0, headingDeg = 0;
};

RobotPose trajectoryPose(const Trajectory &trajectory, double tS);
double sweeperAngle(const Trajectory &trajectory, double tS); // amplitude sin(2 pi t / period), 0 without

} // namespace radar::sim
