// CA-CFAR over cells that average several power spectra (per-ramp processing averages the
// capture's ramps): the alpha for L looks, against its closed form and measured on noise.
#include "cfar.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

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
