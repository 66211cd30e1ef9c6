#pragma once
// Range accuracy analysis (thesis 6.1.2): per frame the "measured" estimate (the thesis'
// maximum: the range of the strongest bin of the band; or the strongest detection of the
// THRESHOLD / CFAR detector, at its peak bin) and the refined estimate (the same peak refined
// below one bin on the frame's power spectrum, core/subbinrefiner.h); their errors over the
// steps beyond the 1 kHz band edge, histograms, and the calibration fit.

#include "reports.h"
#include "spectrumreading.h"
#include "stepannotation.h"

#include <vector>

namespace radar::characterization {

// mean, standard deviation (divided by n, so rms^2 = mean^2 + std^2) and RMS of `errors`.
ErrorStats errorStats(const std::vector<double> &errors);

// Counts of `values` in bins of `widthM` from the bin holding the smallest value.
Histogram histogram(const std::vector<double> &values, double widthM);

// measured = scale * true + offset by least squares (Eigen), with the standard errors of both
// from the residuals; ok false with fewer than 3 points or all true values equal.
LinearFit fitLine(const std::vector<double> &trueM, const std::vector<double> &measuredM);

// Error histogram bins: a tenth of a range bin, at least 1 mm.
double histogramWidthM(double binM);

RangeReport analyseRange(const RangeRun &run);

} // namespace radar::characterization
