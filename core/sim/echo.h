#pragma once
// One echo the sensor receives: the ground truth of what the beam sees, and the input of the
// IF synthesis.

namespace radar::sim {

enum class EchoKind { Reflector, Surface, Mover, Multipath, Sample };

struct Echo {
    EchoKind kind = EchoKind::Reflector;
    int source = -1;            // index in the scene's list (surfaces: walls, then polygon edges)
    double rangeM = 0;          // one-way path length = the range the radar measures
    double amplitude = 0;       // before the receiver chain, full scale = 1
    double phaseRad = 0;        // extra phase of the reflection (pi for a flat surface)
    double radialSpeedMps = 0;  // positive when approaching (thesis convention)
    double x = 0, y = 0, z = 0; // where it comes from (multipath: the mirror image)
    double levelDb = 0;         // expected tone level in dBFS for a configuration (ground truth)
};

} // namespace radar::sim
