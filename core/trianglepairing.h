#pragma once
// Triangle modulation (thesis 3.4.3): a target moving at radial speed v shifts the beat
// frequency by the Doppler f_D = 2 v f_c / c, down on the up-sweep and up on the down-sweep,
// so R_up = R - f_D k and R_down = R + f_D k with k = c T / (2 BW). Pairing one up and one down
// detection gives R = (R_up + R_down) / 2 and v = (R_down - R_up) / (2 k) * c / (2 f_c).

#include "derivedparams.h"
#include "target.h"

#include <vector>

namespace radar {

struct PairingOptions {
    double maxSpeedMps = 30.0;   // pairs implying more are rejected
    double maxLevelDiffDb = 10.0;
};

double rangeShiftPerSpeed(const DerivedParams &derived); // metres of range shift per m/s

std::vector<MovingTarget> pairTriangle(const std::vector<Target> &up, const std::vector<Target> &down,
                                       const DerivedParams &derived, const PairingOptions &options = {});

} // namespace radar
