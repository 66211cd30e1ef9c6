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
    std::string message; // English, for the protocol and the tools
    // The rule broken and its arguments as text, in the order the English message uses them,
    // so that a user interface can say the same in its own language:
    //   range        label, value, lowest, highest
    //   minimum      value, lowest
    //   positive     (none)
    //   step_zero    bandwidth Hz, NINCR, smallest bandwidth Hz
    //   band_width   bandwidth Hz
    //   band         FSTART, start GHz, end GHz, lowest FSTART, highest FSTART
    //   buffer       samples, divider, raw samples, buffer size, most samples, divider
    // and from fromJson() (configjson.h):
    //   not_object   (none)
    //   unknown_key  key
    //   type         key, value as JSON, what is expected
    std::string rule;
    std::vector<std::string> args;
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
