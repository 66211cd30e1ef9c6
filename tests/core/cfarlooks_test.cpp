// CA- and OS-CFAR over cells that average several power spectra (per-ramp processing averages
// the capture's ramps): the alphas for L looks, against closed forms and measured on noise.
#include "cfar.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace radar;

TEST(CfarLooks, OneLookIsThePlainClosedForm)
{
    for (int n : {4, 16, 32})
        for (double pfa : {1e-2, 1e-4})
            EXPECT_NEAR(Cfar::caAlphaLooks(n, 1, pfa), Cfar::caAlpha(n, pfa), 1e-9 * Cfar::caAlpha(n, pfa));
}

TEST(CfarLooks, TwoLooksMatchTheHandSum)
{
    // L = 2: Pfa = (1+t)^-2n + 2n t (1+t)^-(2n+1), t = alpha / n.
    const int n = 8;
    const double alpha = Cfar::caAlphaLooks(n, 2, 1e-3);
    const double t = alpha / n;
    EXPECT_NEAR(std::pow(1 + t, -2 * n) + 2 * n * t * std::pow(1 + t, -(2 * n + 1)), 1e-3, 1e-9);
    EXPECT_LT(alpha, Cfar::caAlpha(n, 1e-3)); // averaged noise needs a lower threshold
}

// Noise cells that each average `looks` exponential powers; the cell under test against alpha
// times the mean of n training cells. The measured false-alarm rate must be the configured one.
double measuredPfa(int n, int looks, double alpha)
{
    std::mt19937_64 rng(12345);
    std::gamma_distribution<double> cell(looks, 1.0 / looks);
    const int trials = 400000;
    int alarms = 0;
    for (int i = 0; i < trials; ++i) {
        double sum = 0;
        for (int j = 0; j < n; ++j)
            sum += cell(rng);
        alarms += cell(rng) > alpha * sum / n;
    }
    return static_cast<double>(alarms) / trials;
}

TEST(CfarLooks, FalseAlarmRateOnAveragedNoiseIsTheConfiguredOne)
{
    const int n = 16, looks = 3;
    const double pfa = 1e-2;
    const double rate = measuredPfa(n, looks, Cfar::caAlphaLooks(n, looks, pfa));
    EXPECT_NEAR(rate, pfa, 0.1 * pfa);
    // The one-look alpha on the same noise is far too strict: what made per ramp blind.
    EXPECT_LT(measuredPfa(n, looks, Cfar::caAlpha(n, pfa)), 0.3 * pfa);
}

// OS-CFAR over the same averaged cells: the k-th smallest of n gamma(L) cells times alpha.
TEST(CfarLooks, OrderedStatisticOneReferenceCellMatchesTheBetaClosedForm)
{
    // n = k = 1: X0 > alpha X1 for two gamma(2) cells is U = X1 / (X0 + X1) < 1 / (1 + alpha)
    // with U ~ Beta(2, 2), so Pfa = 3u^2 - 2u^3, u = 1 / (1 + alpha).
    for (double pfa : {0.2, 1e-2, 1e-3}) {
        const double u = 1.0 / (1.0 + Cfar::osAlphaLooks(1, 1, 2, pfa));
        EXPECT_NEAR(3 * u * u - 2 * u * u * u, pfa, 1e-6 * pfa);
    }
}

TEST(CfarLooks, OrderedStatisticOneLookIsTheProductAndMoreLooksNeedLess)
{
    EXPECT_DOUBLE_EQ(Cfar::osAlphaLooks(16, 12, 1, 1e-4), Cfar::osAlpha(16, 12, 1e-4));
    double previous = Cfar::osAlpha(16, 12, 1e-4);
    for (int looks : {2, 3, 8}) {
        const double alpha = Cfar::osAlphaLooks(16, 12, looks, 1e-4);
        EXPECT_LT(alpha, previous) << looks; // averaged noise fluctuates less
        previous = alpha;
    }
}

namespace {

// The cell under test against alpha times the k-th smallest of n training cells, all averaging
// `looks` exponential powers.
double measuredOsPfa(int n, int k, int looks, double alpha)
{
    std::mt19937_64 rng(4242);
    std::gamma_distribution<double> cell(looks, 1.0 / looks);
    const int trials = 400000;
    std::vector<double> training(static_cast<std::size_t>(n));
    int alarms = 0;
    for (int i = 0; i < trials; ++i) {
        for (double &t : training)
            t = cell(rng);
        std::nth_element(training.begin(), training.begin() + (k - 1), training.end());
        alarms += cell(rng) > alpha * training[static_cast<std::size_t>(k - 1)];
    }
    return static_cast<double>(alarms) / trials;
}

} // namespace

TEST(CfarLooks, OrderedStatisticFalseAlarmRateOnAveragedNoiseIsTheConfiguredOne)
{
    const int n = 16, k = 12, looks = 3;
    const double pfa = 1e-2;
    EXPECT_NEAR(measuredOsPfa(n, k, looks, Cfar::osAlphaLooks(n, k, looks, pfa)), pfa, 0.1 * pfa);
    // The one-look alpha on the same noise: far too strict, as it was for CA.
    EXPECT_LT(measuredOsPfa(n, k, looks, Cfar::osAlpha(n, k, pfa)), 0.3 * pfa);
}

TEST(CfarLooks, OrderedStatisticDetectorUsesTheLooksAlphaOnASpectrum)
{
    // Through Cfar::thresholds: a spectrum of gamma(3) noise cells, OS with its default rank.
    DetectorConfig d;
    d.cfarKind = CfarKind::OrderedStatistic;
    d.falseAlarmProbability = 1e-2;
    const int looks = 3;
    Cfar cfar(d, 1, looks);
    std::mt19937_64 rng(77);
    std::gamma_distribution<float> cell(looks, 1.0f / looks);
    std::vector<float> power(2048), threshold;
    long cells = 0, alarms = 0;
    for (int spectrum = 0; spectrum < 100; ++spectrum) {
        for (float &p : power)
            p = cell(rng);
        const int edge = d.guardCells + d.trainingCells; // full windows only: n = 16, k = 12
        cfar.thresholds(power, edge, static_cast<int>(power.size()) - 1 - edge, threshold);
        for (int i = edge; i < static_cast<int>(power.size()) - edge; ++i) {
            ++cells;
            alarms += power[i] > threshold[i];
        }
    }
    EXPECT_NEAR(static_cast<double>(alarms) / cells, d.falseAlarmProbability, 0.1 * d.falseAlarmProbability);
}
