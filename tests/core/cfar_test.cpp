// CFAR: the scale factors against their closed forms, and the false-alarm rate measured on
// Gaussian noise through the whole processing chain.
#include "cfar.h"
#include "ifprocessor.h"
#include "synthetictone.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace radar;

TEST(Cfar, CellAveragingAlphaMatchesTheClosedForm)
{
    // Pfa = (1 + alpha/N)^-N
    for (int n : {4, 16, 32}) {
        for (double pfa : {1e-2, 1e-4, 1e-6}) {
            const double alpha = Cfar::caAlpha(n, pfa);
            EXPECT_NEAR(std::pow(1 + alpha / n, -n), pfa, pfa * 1e-9);
        }
    }
}

TEST(Cfar, OrderedStatisticAlphaMatchesTheProduct)
{
    const int n = 16, k = 12;
    const double alpha = Cfar::osAlpha(n, k, 1e-4);
    double pfa = 1;
    for (int i = 0; i < k; ++i)
        pfa *= (n - i) / (n - i + alpha);
    EXPECT_NEAR(pfa, 1e-4, 1e-9);
}

namespace {

double measuredFalseAlarmRate(CfarKind kind, double pfa, int padding)
{
    // The whole capture: its noise bins are exponentially distributed, as alpha assumes (the
    // per-ramp average of three ramps is not).
    RadarConfig c;
    c.processing.ramps = RampProcessing::WholeCapture;
    c.processing.padding = padding;
    c.detector.cfarKind = kind;
    c.detector.falseAlarmProbability = pfa;
    IfProcessor p(c);
    Cfar cfar(c.detector, padding);
    std::mt19937 rng(99);
    std::vector<float> threshold;
    long cells = 0, alarms = 0;
    for (int frame = 0; frame < 3000; ++frame) {
        const auto codes = radar::test::makeCapture(c.adc.samples, p.derived().sampleRateHz, {}, 200.0, rng);
        const Spectrum &s = p.process(codes);
        cfar.thresholds(s.power, s.firstBandBin, s.lastBandBin, threshold);
        // With padding, count only the independent (unpadded) bins.
        for (int i = s.firstBandBin; i <= s.lastBandBin; ++i) {
            if (i % padding != 0)
                continue;
            ++cells;
            alarms += s.power[i] > threshold[i];
        }
    }
    return static_cast<double>(alarms) / static_cast<double>(cells);
}

} // namespace

TEST(Cfar, CellAveragingFalseAlarmRateIsWithinAFactorTwo)
{
    const double rate = measuredFalseAlarmRate(CfarKind::CellAveraging, 1e-3, 1);
    EXPECT_GT(rate, 0.5e-3);
    EXPECT_LT(rate, 2e-3);
}

TEST(Cfar, OrderedStatisticFalseAlarmRateIsWithinAFactorTwo)
{
    const double rate = measuredFalseAlarmRate(CfarKind::OrderedStatistic, 1e-3, 1);
    EXPECT_GT(rate, 0.5e-3);
    EXPECT_LT(rate, 2e-3);
}

TEST(Cfar, ThresholdScalesWithTheLocalNoise)
{
    DetectorConfig d;
    d.guardCells = 1;
    d.trainingCells = 4;
    Cfar cfar(d, 1);
    std::vector<float> power(64, 1.0f), threshold;
    for (int i = 32; i < 64; ++i)
        power[i] = 10.0f;
    cfar.thresholds(power, 1, 62, threshold);
    const double alpha = Cfar::caAlpha(8, d.falseAlarmProbability);
    EXPECT_NEAR(threshold[10], alpha * 1.0, 1e-4 * alpha);
    EXPECT_NEAR(threshold[50], alpha * 10.0, 1e-3 * alpha);
    EXPECT_NEAR(cfar.noiseAt(threshold, 50), 10.0, 1e-4);
    // At the very end the window is clipped to the cells that exist, alpha recomputed for them.
    EXPECT_NEAR(threshold[62], Cfar::caAlpha(4, d.falseAlarmProbability) * 10.0, 1e-2);
}
