#pragma once
// The results of the four procedures as plain data: what the analyses compute, the JSON writer
// (reportjson.h) prints and the wizards plot. NaN marks a value that could not be determined
// (a half-power crossing outside the scan, too few points for a fit).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace radar::characterization {

// --- beam (thesis 6.1.1) ---
struct Sidelobe {
    double angleDeg = 0;
    double levelDb = 0;   // relative to the cross-section's maximum
};

// Least-squares Gaussian of the main lobe in dB: level = peak - 10 log10(2) ((a - centre)/(w/2))^2,
// i.e. a parabola in dB, fitted to the nodes above -6 dB around the maximum.
struct GaussianFit {
    bool ok = false;
    double centreDeg = 0;
    double widthDeg = 0;      // full width at half power
    double peakDb = 0;
    double widthStdDeg = 0;   // standard error of the width
};

struct CrossSection {
    std::vector<double> anglesDeg;
    std::vector<double> levelsDb;   // relative to the cross-section's maximum
    double peakDeg = 0;
    double widthDeg = 0;            // half power, interpolated between nodes (NaN: not inside the scan)
    std::vector<Sidelobe> sidelobes;  // local maxima outside the main lobe, strongest first
    GaussianFit fit;
};

struct BeamNode {
    double panDeg = 0, tiltDeg = 0;
    double levelDb = 0;             // relative to the strongest node
};

struct BeamReport {
    double reflectorM = 0;          // found by the check, kept by the range gate
    double gateFromM = 0, gateToM = 0;
    std::vector<BeamNode> nodes;
    std::optional<CrossSection> horizontal;  // along pan through the maximum (not scanned: empty)
    std::optional<CrossSection> vertical;    // along tilt
};

// --- range (thesis 6.1.2) ---
struct ErrorStats {
    double meanM = 0, stdM = 0, rmsM = 0;
    int n = 0;
};

// measured = scale * true + offset, least squares, with standard errors.
struct LinearFit {
    bool ok = false;
    double scale = 1, offsetM = 0;
    double scaleStd = 0, offsetStdM = 0;
    int n = 0;
};

struct Histogram {
    double fromM = 0, binWidthM = 0;
    std::vector<int> counts;
};

struct RangeStepResult {
    double trueM = 0;
    std::vector<double> measuredM;  // one per frame: the detector's peak bin (thesis: maximum)
    std::vector<double> refinedM;   // one per frame: refined below one bin
    std::vector<std::uint64_t> seqs;  // the frame of each estimate (a frame without one is left out)
    std::vector<float> meanDb;      // mean spectrum of the step (power mean), a row of the image
};

struct RangeReport {
    double minValidM = 0;           // the 1 kHz band edge: only true ranges beyond count
    double binM = 0;
    std::vector<RangeStepResult> steps;
    ErrorStats error, refinedError;
    Histogram histogram, refinedHistogram;
    LinearFit fit;                  // of the refined estimates
};

// --- materials (thesis 6.2.1) ---
struct MaterialResult {
    std::string name;
    double transmittanceDb = 0;
    double reflectivityDb = 0;
};

struct MaterialsReport {
    double referenceDb = 0;         // the reflector's level without a sample (dBFS)
    double airReflectivityDb = 0;   // level at the sample's bin without a sample, re reference
    double reflectorM = 0, sampleM = 0;
    int reflectorBin = 0, sampleBin = 0;
    std::vector<MaterialResult> samples;
    std::vector<std::string> spectrumNames;        // "air" first
    std::vector<std::vector<float>> meanSpectraDb; // power mean per step, for thesis Fig. 6.8
    double binM = 0;
};

// --- visibility (thesis 6.2.2) ---
struct AngleLevel {
    double angleDeg = 0;
    double levelDb = 0;             // relative to the strongest angle
};

struct VisibilityReport {
    std::string material;
    double distanceM = 0;
    std::vector<AngleLevel> angles;
    // Full width at -3 dB: of the least-squares lobe over a floor (lobeanalysis.h) when it
    // fits, else the interpolated crossing of the levels (NaN: not inside the scan).
    double visibilityDeg = 0;
    double rawVisibilityDeg = 0;    // the interpolated crossing of the levels themselves
    double centreDeg = 0;           // where the lobe is (normal incidence)
    // The power mean of the levels more than visibilityDeg from the centre, i.e. beyond twice
    // the half-power angle, relative to the strongest (NaN: no angle out there).
    double diffuseDb = 0;
};

} // namespace radar::characterization
