#pragma once
// Where a mover is at time t: along its polyline at constant speed; a looping mover's path is
// closed (last point back to the first, so a two-point path walks back and forth), a
// non-looping one stops at its last point.

#include "geometry.h"
#include "scene.h"

namespace radar::sim {

struct MoverState {
    Vec2 position;
    Vec2 velocity; // m/s
};

MoverState moverState(const Mover &mover, double tS);

} // namespace radar::sim
