#pragma once
// Beam pattern analysis (thesis 6.1.1) of a run: the reflector found in the check frames, each
// node's level read inside the range gate, the map relative to the strongest node, and the
// cross-sections through it.

#include "reports.h"
#include "spectrumreading.h"
#include "stepannotation.h"

#include <string>

namespace radar::characterization {

// A target "stands out" this far above the band's median level.
inline constexpr double kTargetMarginDb = 10.0;

// The reflector: the strongest bin of the band in the power mean of `frames`. False with
// `reason` when nothing stands kTargetMarginDb above the band's median.
bool findReflector(const std::vector<Frame> &frames, const SpectrumGeometry &g, double &rangeM, std::string &reason);

// The level (dB) of the strongest bin of the power mean within the gate [fromM, toM].
double gatedLevelDb(const std::vector<Frame> &frames, const SpectrumGeometry &g, double fromM, double toM);

BeamReport analyseBeam(const BeamRun &run);

} // namespace radar::characterization
