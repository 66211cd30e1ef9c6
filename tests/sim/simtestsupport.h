#pragma once
// Shared helpers of the simulator tests: scenes built in code, acquisitions run through the
// core's chain, levels read on the core's dB spectrum.

#include "derivedparams.h"
#include "radarconfig.h"
#include "scene.h"
#include "signalchain.h"
#include "simulator.h"

#include <cstdint>
#include <string>
#include <vector>

namespace radar::sim::test {

// An empty scene (built-in materials, sensor at the origin, 1.3 m high, facing +x).
Scene emptyScene(const std::string &name = "test");
Reflector reflectorAt(double x, double y, double z = 1.3, double rcsDbsm = 10.0);

// Mean power level (dB, linear mean of `count` acquisitions) at `bin` of the core's spectrum.
double meanLevelAt(Simulator &sim, const RadarConfig &config, const SensorState &state, int bin, int count = 10);
// Highest level (dB) between the bins nearest two ranges, one acquisition.
double peakLevel(Simulator &sim, const RadarConfig &config, const SensorState &state, double fromM, double toM);
// Echo power (dB): the power of every bin between the bins nearest two ranges, summed, one
// acquisition. Unlike the peak, it counts an echo spread over range (a diffuse surface) whole.
double echoPower(Simulator &sim, const RadarConfig &config, const SensorState &state, double fromM, double toM);

std::string projectScene(const std::string &file);  // path under resources/scenes

} // namespace radar::sim::test
