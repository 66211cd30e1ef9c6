#pragma once
// Ideal range profiles ray-cast from a ground truth: a simple stand-in for the simulator that
// the engine's tests and benchmark use. Flat surfaces reflect specularly within their
// visibility angle and fall to their diffuse floor beyond it (thesis 6.2.2), see through by
// their transmittance, echo power falls with 1/d^2, the beam has a Gaussian two-way pattern.

#include "groundtruth.h"
#include "measurement.h"

#include <cstdint>
#include <random>
#include <vector>

namespace radar::mapping {

struct IdealProfileOptions {
    double binM = 0.2013;        // Table 4.1's bin
    int bins = 145;              // DC to Nyquist at 288 samples
    double beamWidthDeg = 26.0;  // two-way half-power width
    double noiseFloorDb = -75.0; // thermal floor
    double levelAt1mDb = -10.0;  // normal-incidence echo of a 0 dB surface at 1 m
    double jitterDb = 0.0;       // standard deviation of Gaussian dB noise per bin
    double rayStepDeg = 0.25;
    std::uint64_t seed = 1;
};

class IdealProfiler {
public:
    IdealProfiler(GroundTruth truth, IdealProfileOptions options);
    std::vector<float> profile(const SensorPose &pose);
    Measurement measure(const SensorPose &pose);
    const IdealProfileOptions &options() const { return m_o; }

private:
    struct Hit {
        double d;
        const Surface *s;
        double cosIncidence;
    };
    void castRay(double x, double y, double angle, double gainLin, std::vector<double> &power);

    GroundTruth m_truth;
    IdealProfileOptions m_o;
    std::mt19937_64 m_rng;
    std::vector<Hit> m_hits;
};

} // namespace radar::mapping
