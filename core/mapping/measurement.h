#pragma once
// What the mapping engine eats (thesis 5.2): the sensor pose and a range-response vector.

#include "frame.h"

#include <optional>
#include <string>
#include <vector>

namespace radar::mapping {

struct SensorPose {
    double x = 0, y = 0, z = 0;
    double headingDeg = 0; // world azimuth of the boresight: mount heading + sweeper + pan
};

struct Measurement {
    SensorPose pose;
    std::vector<float> db; // range profile in dB, bin i at range i * binM
    double binM = 0;
};

// A SPECTRUM frame with a known pose as a measurement (protocol.md: the header's pose is the
// sensor mount's, the sweeper and pan angles add to its heading). On failure returns nothing
// and `error` says why.
std::optional<Measurement> measurementFromFrame(const Frame &frame, double binM, std::string &error);

} // namespace radar::mapping
