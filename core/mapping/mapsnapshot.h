#pragma once
// A consistent copy of the map for readers (the GUI's live view, the writers, the evaluation):
// taken under the engine's lock, then read without it.

#include "measurement.h"

#include <cstdint>
#include <string>
#include <vector>

namespace radar::mapping {

struct MapSnapshot {
    std::string algorithm;    // "radar" or "logodds"
    double resolution = 0.05;
    int originX = 0, originY = 0; // world cell index of column 0 / row 0 (row 0 = south)
    int width = 0, height = 0;
    std::vector<float> occupancy;            // p(O) in [0, 1]; 0.5 where nothing is known
    std::vector<std::uint8_t> directions;    // scanned direction bins per cell; 0 = never seen
    std::vector<float> normalX, normalY;     // estimated normal (0, 0 = none); radar only
    std::vector<float> aMax;                 // return that set the normal; radar only
    std::vector<float> pMin;                 // confidence bound; radar only
    int directionBins = 1;
    std::vector<SensorPose> trajectory;      // every integrated pose, in order
    std::uint64_t measurements = 0;
    std::uint64_t version = 0;               // grows with every change

    std::size_t cells() const { return static_cast<std::size_t>(width) * height; }
    std::size_t index(int col, int row) const { return static_cast<std::size_t>(row) * width + col; }
    double originXm() const { return originX * resolution; } // world x of the lower-left corner
    double originYm() const { return originY * resolution; }
    double cellCentreX(int col) const { return (originX + col + 0.5) * resolution; }
    double cellCentreY(int row) const { return (originY + row + 0.5) * resolution; }
    bool observed(std::size_t i) const { return !directions.empty() && directions[i] > 0; }
};

} // namespace radar::mapping
