#pragma once
// How the procedures read levels on the core's dB spectrum: the geometry of a configuration's
// spectrum, the power mean of a step's frames, the strongest bin of a band, the range gate.

#include "frame.h"
#include "radarconfig.h"

#include <vector>

namespace radar::characterization {

struct SpectrumGeometry {
    double binM = 0;
    double bandwidthHz = 0;
    double rangeMinM = 0;     // 1 kHz band edge (CONFigure:DERived? range_min_m)
    int binCount = 0;
    int firstBandBin = 0, lastBandBin = 0;  // as the core's IfProcessor marks the band
    int windowLength = 0, fftLength = 0;
    WindowKind window = WindowKind::Rectangular;
    int binOfRange(double rangeM) const;    // nearest bin, clamped to the spectrum
};

SpectrumGeometry geometryOf(const RadarConfig &config);

// Power mean over the frames, bin by bin, in dB (the thesis averages its 10 measurements; a mean
// in power is the mean of the echo, not of its logarithm). Frames shorter than the longest are
// ignored beyond their end. Empty when there are no frames.
std::vector<double> meanPowerDb(const std::vector<Frame> &frames);

// The bin with the highest level in [lo, hi] (clamped to the spectrum); -1 when empty.
int strongestBin(const std::vector<double> &db, int lo, int hi);
int strongestBin(const std::vector<float> &db, int lo, int hi);

// Half a ramp's range resolution plus half a bin: c / (4 BW) + bin_m / 2. A whole capture of
// ramps that each restart the sweep is a line spectrum at multiples of 1/T, so the echo's
// energy sits on the thesis' "stripes" (Fig. 6.4), up to this far from its true range.
double gateHalfWidthM(const SpectrumGeometry &g);

// The median level of the band, as the noise reference for "a target stands out".
double bandMedianDb(const std::vector<double> &db, const SpectrumGeometry &g);

} // namespace radar::characterization
