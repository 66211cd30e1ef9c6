#pragma once
// Reading a lobe from levels sampled at angles (a beam cross-section, a visibility scan): the
// half-power width interpolated between nodes, the sidelobes, and a least-squares Gaussian fit
// of the main lobe. Pure functions; the angles must be increasing.

#include "reports.h"

#include <vector>

namespace radar::characterization {

inline constexpr double kHalfPowerDb = 3.010299956639812;  // 10 log10(2)

// A sidelobe is a local maximum outside the main lobe that stands at least
// kSidelobeProminenceDb above the higher of the minima either side of it and no lower than
// kSidelobeFloorDb relative to the maximum: noise ripples in the floor are not sidelobes.
inline constexpr double kSidelobeProminenceDb = 3.0;
inline constexpr double kSidelobeFloorDb = -20.0;

// Full width between the half-power crossings either side of the maximum, each interpolated
// linearly (in dB) between the two nodes around it; NaN when a side never falls that low.
double halfPowerWidth(const std::vector<double> &anglesDeg, const std::vector<double> &levelsDb);
// The crossings themselves (NaN when missing).
void halfPowerCrossings(const std::vector<double> &anglesDeg, const std::vector<double> &levelsDb, double &leftDeg,
                        double &rightDeg);

// Local maxima outside the main lobe (which reaches from the maximum past the half-power points
// down to the first local minimum on each side), strongest first, levels relative to the maximum.
std::vector<Sidelobe> findSidelobes(const std::vector<double> &anglesDeg, const std::vector<double> &levelsDb);

// Least squares of a parabola in dB (a Gaussian in power) through the contiguous nodes around
// the maximum within `spanDb` of it; ok false with fewer than 3 such nodes or an upward parabola.
GaussianFit fitGaussianLobe(const std::vector<double> &anglesDeg, const std::vector<double> &levelsDb,
                            double spanDb = 6.0);

// Least squares in power of a specular lobe over a floor, A exp(-4 ln2 ((a - c) / w)^2) + F,
// to every node: the amplitudes by linear least squares for each (c, w) of a coarse then a fine
// grid. A rough surface's speckle moves single nodes by several dB, which a crossing of the raw
// levels follows but this fit averages out.
struct LobeOverFloorFit {
    bool ok = false;
    double centreDeg = 0;
    double lobeWidthDeg = 0;   // w
    double floorDb = 0;        // F relative to A + F (the fitted level at the centre)
    double widthDeg = 0;       // full width where A g + F falls to half of A + F
};
LobeOverFloorFit fitLobeOverFloor(const std::vector<double> &anglesDeg, const std::vector<double> &levelsDb);

// Everything above, levels re-expressed relative to the maximum.
CrossSection analyseCrossSection(const std::vector<double> &anglesDeg, const std::vector<double> &levelsDb);

} // namespace radar::characterization
