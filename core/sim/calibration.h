#pragma once
// Material calibration, once per configuration and scene (scene.md: the values are defined
// operationally). The materials procedure reads, on the core's dB spectrum, the reference
// reflector's bin (5 m) and the sample's bin (sample.distance_m): transmittance = reflector level
// with the sample - without; reflectivity = level at the sample's bin with the sample - reflector
// level without. Those bins also hold the other echo's leakage (a whole capture of ramps that
// restart their phase leaks like a one-ramp window: the thesis' "air" reads -6 dB at 3 m), so
// the physical factors are not simply 10^(dB/20). The calibration synthesises both echoes
// without noise, takes the same DFT bins as the core (DC removed, the configured window and
// padding), and solves |t R + k S| = the configured levels for the transmission factor t and
// the reflection factor k of each material.

#include "echomodel.h"
#include "ifsynthesizer.h"
#include "radarconfig.h"

namespace radar::sim {

MaterialFactors calibrateMaterials(const EchoModel &model, double sampleDistanceM, const RadarConfig &config,
                                   const DerivedParams &derived, const IfSynthesizer &synth);

// The factors without calibration: 10^(transmittance/20), 10^(reflectivity/20).
MaterialFactors nominalFactors(const EchoModel &model);

} // namespace radar::sim
