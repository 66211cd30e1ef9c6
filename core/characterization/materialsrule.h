#pragma once
// The materials measurement's rules (scene.md: the values are defined operationally, on the
// radar's own dB spectrum), one implementation for the procedure, its analysis and the
// simulator's calibration:
//  - the reflector level: the highest bin within c/(4 BW) + bin_m/2 of the reflector's range
//    (5 m; half the range resolution of one ramp, spectrumreading.h gateHalfWidthM), chosen on
//    the reference (no sample, "air") and read at that same bin with a sample;
//  - the sample level: the bin nearest the sample's distance (3 m);
//  - transmittance = reflector level with the sample - reflector level without;
//  - reflectivity  = sample level with the sample   - reflector level without.

#include "derivedparams.h"

#include <utility>
#include <vector>

namespace radar::characterization {

inline constexpr double kMaterialsReflectorM = 5.0;
inline constexpr double kMaterialsSampleM = 3.0;

// The bins [first, last] the reflector level is read from.
std::pair<int, int> reflectorBins(const DerivedParams &derived, double reflectorM = kMaterialsReflectorM);
int sampleBin(const DerivedParams &derived, double sampleM = kMaterialsSampleM);

struct MaterialsReference {
    int reflectorBin = 0;
    int sampleBin = 0;
    double referenceDb = 0;     // the reflector level without a sample
    double airAtSampleDb = 0;   // the level at the sample's bin without a sample
};

// The reference from the air spectrum (dB per bin).
MaterialsReference materialsReference(const std::vector<double> &airDb, const DerivedParams &derived,
                                      double reflectorM = kMaterialsReflectorM, double sampleM = kMaterialsSampleM);
double transmittanceDb(const MaterialsReference &ref, const std::vector<double> &withSampleDb);
double reflectivityDb(const MaterialsReference &ref, const std::vector<double> &withSampleDb);

} // namespace radar::characterization
