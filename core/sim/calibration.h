#pragma once
// Material calibration, once per configuration and scene (scene.md: the values are defined
// operationally). The materials procedure's rules (core/characterization materialsrule.h: the
// reflector level read at the highest bin within c/(4 BW) + bin_m/2 of 5 m, the sample level at
// the bin nearest sample.distance_m, transmittance and reflectivity as their differences from
// the reference) are the characterization library's; this file only makes the simulator obey
// them. Those bins also hold the other echo's leakage (the thesis' "air" reads -6 dB at 3 m), so
// the physical factors are not simply 10^(dB/20). The calibration synthesises both echoes
// without noise, processes them with the core's own IfProcessor (whole capture or per ramp,
// the configured window and padding), and solves power(t R + k S) = the configured levels for
// the transmission factor t and the reflection factor k of each material; in per-ramp mode the
// power is the ramps' average, so the cross term is read from the power of R + S.

#include "echomodel.h"
#include "ifsynthesizer.h"
#include "radarconfig.h"

namespace radar::sim {

MaterialFactors calibrateMaterials(const EchoModel &model, double sampleDistanceM, const RadarConfig &config,
                                   const DerivedParams &derived, const IfSynthesizer &synth);

// The factors without calibration: 10^(transmittance/20), 10^(reflectivity/20).
MaterialFactors nominalFactors(const EchoModel &model);

} // namespace radar::sim
