#pragma once
// Visibility analysis (thesis 6.2.2): the surface's echo at each angle, relative to the
// strongest; the full width at half power (-3 dB), from a least-squares lobe over a floor
// (fitLobeOverFloor: a rough surface's speckle moves single angles by +-3 dB, enough to put a
// raw crossing anywhere), with the raw interpolated crossing beside it; the diffuse floor, the
// power mean of the angles more than that full width from the lobe's centre, i.e. beyond twice
// the half-power angle.

#include "reports.h"
#include "spectrumreading.h"
#include "stepannotation.h"

#include <vector>

namespace radar::characterization {

// The echo of a surface `distanceM` away: the power of the mean spectrum summed over the band's
// bins from half to twice the distance, in dB. Seen obliquely a rough surface's echo spreads
// over every range the beam lights, so a peak bin would undercount it.
double surfaceEchoDb(const std::vector<Frame> &frames, const SpectrumGeometry &g, double distanceM);

// From levels at increasing angles (any reference): the report's angles, width and floor.
void analyseVisibilityLevels(const std::vector<double> &anglesDeg, const std::vector<double> &levelsDb,
                             VisibilityReport &report);

VisibilityReport analyseVisibility(const VisibilityRun &run);

} // namespace radar::characterization
