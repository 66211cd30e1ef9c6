#pragma once
// Constant false-alarm rate thresholds on a power spectrum. The scale factor alpha is chosen
// for the requested false-alarm probability under exponentially distributed noise power
// (square-law detection of complex Gaussian noise):
//   CA: Pfa = (1 + alpha/N)^-N                      -> alpha = N (Pfa^(-1/N) - 1)
//   OS: Pfa = prod_{i=0}^{k-1} (N - i) / (N - i + alpha)  (solved for alpha numerically)
// Cells that average L looks (per-ramp processing averages the capture's ramps) are gamma(L)
// distributed instead; both alphas then come from the gamma false-alarm equations (caAlphaLooks,
// osAlphaLooks), or the threshold sits several dB too high.
// N = training cells on both sides together; cells beyond the spectrum's ends are left out
// and alpha recomputed for the smaller N. Guard and training cells are counted in resolution
// cells (1/T of the analysed segment): with zero padding each spans `cellScale` FFT bins, and
// alpha is that of the independent cells, since padded bins are interpolations of them.

#include "radarconfig.h"

#include <vector>

namespace radar {

class Cfar {
public:
    Cfar() = default;
    // `looks`: how many independent power spectra each cell averages (the ramps of a capture in
    // per-ramp mode, 1 otherwise). Averaged noise fluctuates less, so the same false-alarm
    // probability needs a lower CA threshold; with the one-look alpha, per-ramp detection set its
    // threshold ~3.5 dB too high and saw nothing in the default room.
    Cfar(const DetectorConfig &config, int cellScale, int looks = 1);

    // threshold[i] for every i in [lo, hi] (0 elsewhere), from power over [0, power.size()).
    // The per-cell geometry is computed once for a given (size, lo, hi) and reused.
    void thresholds(const std::vector<float> &power, int lo, int hi, std::vector<float> &threshold);
    // The noise estimate behind threshold[i] of the last call: threshold / alpha.
    double noiseAt(const std::vector<float> &threshold, int i) const;

    static double caAlpha(int trainingCells, double pfa);
    // CA-CFAR alpha for cells that average `looks` exponential powers (gamma distributed): solves
    // sum_{k<L} C(nL+k-1, k) t^k / (1+t)^(nL+k) = pfa for t = alpha / n; looks 1 is caAlpha.
    static double caAlphaLooks(int trainingCells, int looks, double pfa);
    static double osAlpha(int trainingCells, int rank, double pfa);
    // OS-CFAR alpha for cells that average `looks` exponential powers: with z the reference
    // cells' k-th smallest (in units of the per-look mean, gamma(L, 1) distributed cells),
    //   Pfa = integral Q_L(alpha z) k C(n,k) P_L(z)^(k-1) Q_L(z)^(n-k) g_L(z) dz,
    // g_L the gamma(L) density, P_L its distribution, Q_L = 1 - P_L = e^-x sum_{j<L} x^j / j!.
    // No closed form for L > 1: the integral by Simpson's rule on a fixed grid, alpha by
    // bisection; looks 1 is osAlpha. Solved once per (n, k, L, pfa) in a process, then kept.
    static double osAlphaLooks(int trainingCells, int rank, int looks, double pfa);
    int osRank(int trainingCells) const;

private:
    void prepare(int size, int lo, int hi);
    void caThresholds(const std::vector<float> &power, std::vector<float> &threshold);
    void osThresholds(const std::vector<float> &power, std::vector<float> &threshold);
    const float *boxSums(const float *p, int size, int length);
    double alphaFor(int independentCells) const;

    DetectorConfig m_config;
    int m_cellScale = 1;
    int m_looks = 1;
    int m_guard = 0, m_training = 0;   // in bins
    int m_size = -1, m_lo = 0, m_hi = -1;
    std::vector<float> m_alpha;        // per cell in [lo, hi]
    std::vector<float> m_caFactor;     // alpha / reference cell count, per cell
    std::vector<float> m_scratch;
    std::vector<float> m_box;
    std::vector<float> m_level;
    std::vector<float> m_level2;
    std::vector<double> m_head;
    std::vector<double> m_tail;
};

} // namespace radar
