#pragma once
// Material calibration, once per configuration and scene (scene.md: the values are defined
// operationally). The materials procedure reads levels on the core's dB spectrum:
//  - the reflector level: the highest bin within c/(4 BW) + bin_m/2 of 5 m (half the range
//    resolution of one ramp: a whole capture of ramps that each restart the sweep is a line
//    spectrum at multiples of 1/T, so the echo's energy sits on the "stripes" of thesis Fig. 6.4
//    rather than in the bin nearest 5 m);
//  - the sample level: the bin nearest sample.distance_m;
// transmittance = reflector level with the sample - without; reflectivity = sample level with
// the sample - reflector level without. Those bins also hold the other echo's leakage (the
// thesis' "air" reads -6 dB at 3 m), so the physical factors are not simply 10^(dB/20). The
// calibration synthesises both echoes without noise, takes the same DFT bins as the core (DC
// removed, the configured window and padding, whole capture), and solves |t R + k S| = the
// configured levels for the transmission factor t and the reflection factor k of each material.

#include "echomodel.h"
#include "ifsynthesizer.h"
#include "radarconfig.h"

#include <utility>

namespace radar::sim {

MaterialFactors calibrateMaterials(const EchoModel &model, double sampleDistanceM, const RadarConfig &config,
                                   const DerivedParams &derived, const IfSynthesizer &synth);

// The bins [first, last] the reflector level is read from (the procedure's definition above).
std::pair<int, int> reflectorBins(const DerivedParams &derived);

// The factors without calibration: 10^(transmittance/20), 10^(reflectivity/20).
MaterialFactors nominalFactors(const EchoModel &model);

} // namespace radar::sim
