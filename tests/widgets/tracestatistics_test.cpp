#include "tracestatistics.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace radar::widgets;

namespace {
// Feeds `from` dB until t=0, then `to` dB for `seconds` at `rate` frames/s; returns the average.
float stepResponse(double rate, double seconds, double tau, float from, float to)
{
    TraceStatistics t;
    t.setAverageTimeConstant(tau);
    std::vector<float> a(4, from), b(4, to);
    t.add(a, 0.0);
    const int n = static_cast<int>(std::lround(seconds * rate));
    for (int i = 1; i <= n; ++i)
        t.add(b, i / rate);
    return t.average()[0];
}
double power(double db) { return std::pow(10.0, db / 10.0); }
} // namespace

TEST(TraceStatistics, WeightIsOneMinusExpOfTimeStepOverTau)
{
    EXPECT_NEAR(TraceStatistics::averagingWeight(0.1, 0.5), 1.0 - std::exp(-0.2), 1e-12);
    EXPECT_DOUBLE_EQ(TraceStatistics::averagingWeight(0.1, 0.0), 1.0);
}

TEST(TraceStatistics, StepResponseFollowsTheTimeConstantInPower)
{
    const double tau = 0.4, t = 0.4;
    const float avg = stepResponse(100.0, t, tau, -60.0f, -20.0f);
    const double expected = power(-60) + (power(-20) - power(-60)) * (1.0 - std::exp(-t / tau));
    EXPECT_NEAR(avg, 10.0 * std::log10(expected), 0.01);
}

TEST(TraceStatistics, SameFeelAtAnyFrameRate)
{
    const float slow = stepResponse(25.0, 0.6, 0.5, -70.0f, -30.0f);
    const float fast = stepResponse(1000.0, 0.6, 0.5, -70.0f, -30.0f);
    EXPECT_NEAR(slow, fast, 0.05);
}

TEST(TraceStatistics, PeakDecaysAtTheSetRateAndMinHolds)
{
    TraceStatistics t;
    t.setPeakDecay(20.0);
    std::vector<float> high(3, -10.0f), low(3, -80.0f);
    t.add(high, 0.0);
    t.add(low, 0.5);
    EXPECT_NEAR(t.peak()[1], -10.0f - 20.0f * 0.5f, 1e-4);
    EXPECT_FLOAT_EQ(t.minimum()[1], -80.0f);
    t.add(high, 1.0);
    EXPECT_FLOAT_EQ(t.peak()[1], -10.0f);
    EXPECT_FLOAT_EQ(t.minimum()[1], -80.0f);
    t.resetHolds();
    EXPECT_FLOAT_EQ(t.minimum()[1], -10.0f);
}

TEST(TraceStatistics, ADifferentLengthRestartsEveryTrace)
{
    TraceStatistics t;
    t.add(std::vector<float>(4, -10.0f), 0.0);
    t.add(std::vector<float>(6, -50.0f), 0.1);
    EXPECT_EQ(t.average().size(), 6u);
    EXPECT_FLOAT_EQ(t.average()[0], -50.0f);
    EXPECT_EQ(t.frames(), 1);
}
