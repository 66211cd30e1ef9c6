#pragma once

#include <vector>

namespace radar {

// A detection: its position refined below one FFT bin and its level in dBFS.
struct Target {
    double bin = 0;       // fractional bin
    double rangeM = 0;
    double levelDb = 0;
    double snrDb = 0;     // above the detector's noise estimate (0 for MAX and THRESHOLD)
};

// Triangle modulation: an up-sweep and a down-sweep detection paired (thesis 3.4.3).
struct MovingTarget {
    double rangeM = 0;
    double radialSpeedMps = 0; // positive when approaching, as the thesis counts it
    double levelDb = 0;
};

} // namespace radar
