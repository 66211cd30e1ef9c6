#pragma once
// Constant false-alarm rate thresholds on a power spectrum. The scale factor alpha is chosen
// for the requested false-alarm probability under exponentially distributed noise power
// (square-law detection of complex Gaussian noise):
//   CA: Pfa = (1 + alpha/N)^-N                      -> alpha = N (Pfa^(-1/N) - 1)
//   OS: Pfa = prod_{i=0}^{k-1} (N - i) / (N - i + alpha)  (solved for alpha numerically)
// N = training cells on both sides together; cells beyond the spectrum's ends are left out
// and alpha recomputed for the smaller N.

#include "radarconfig.h"

#include <vector>

namespace radar {

class Cfar {
public:
    Cfar() = default;
    explicit Cfar(const DetectorConfig &config);

    // threshold[i] for every i in [lo, hi], from power over [0, power.size()).
    void thresholds(const std::vector<float> &power, int lo, int hi, std::vector<float> &threshold);

    static double caAlpha(int trainingCells, double pfa);
    static double osAlpha(int trainingCells, int rank, double pfa);
    int osRank(int trainingCells) const;

private:
    void caThresholds(const std::vector<float> &power, int lo, int hi, std::vector<float> &threshold);
    void osThresholds(const std::vector<float> &power, int lo, int hi, std::vector<float> &threshold);
    double alphaFor(int n);

    DetectorConfig m_config;
    std::vector<double> m_alphaByN; // cache: index = training cell count
    std::vector<double> m_prefix;
    std::vector<float> m_scratch;
};

} // namespace radar
