#pragma once
// Field-by-field validation of a RadarConfig: the one implementation the server, the GUI and
// the tools share. Every message says what is wrong and what is allowed.

#include "radarconfig.h"

#include <string>
#include <vector>

namespace radar {

struct FieldError {
    std::string field;   // "fstart", "samples", ... (see configjson.h for the JSON keys)
    int scpiCode = -222; // -222 data out of range, -221 settings conflict
    std::string message;
};

std::vector<FieldError> validate(const RadarConfig &config);

// All messages joined with "; ", for a one-line answer.
std::string joinMessages(const std::vector<FieldError> &errors);

// Allowed ranges, shared with the GUI's spin boxes.
struct ConfigLimits {
    static constexpr int slopeMin = 1, slopeMax = 1023;
    static constexpr int nincrMin = 1, nincrMax = 4095;
    static constexpr int dividerMin = 1, dividerMax = 512;
    static constexpr int samplesMin = 16;
    static constexpr int paddingMin = 1, paddingMax = 16;
    static constexpr int guardMax = 32;
    static constexpr int trainingMin = 1, trainingMax = 64;
    static constexpr double thresholdMinDb = -200.0, thresholdMaxDb = 50.0;
    static constexpr double pfaMin = 1.0e-12, pfaMax = 0.5;
    static std::int64_t fstartMin();              // 24.000 GHz
    static std::int64_t fstartMax(double bandwidthHz); // top of the band minus the sweep
};

} // namespace radar
