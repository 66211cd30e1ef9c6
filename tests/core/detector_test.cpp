// The detectors on synthetic captures: which targets each mode reports, refined and levelled.
#include "detector.h"
#include "signalchain.h"
#include "synthetictone.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace radar;
using radar::test::makeCapture;

namespace {

std::vector<std::int16_t> twoTargets(const IfProcessor &p, std::mt19937 &rng, double sigma = 2.0)
{
    // 5.03 m at -12 dBFS and 11.4 m at -26 dBFS, over a noise floor.
    const double k = p.derived().rangePerHzM;
    return makeCapture(p.config().adc.samples, p.derived().sampleRateHz,
                       {{5.03 / k, 2048 * std::pow(10, -12 / 20.0), 0.4}, {11.4 / k, 2048 * std::pow(10, -26 / 20.0), 2.0}},
                       sigma, rng);
}

RadarConfig withMode(DetectorMode mode)
{
    // The synthetic tones run on through the capture (no ramp restarts): the detector is tested
    // on their whole-capture spectrum, where each is one clean line.
    RadarConfig c;
    c.processing.ramps = RampProcessing::WholeCapture;
    c.processing.window = WindowKind::Hann;
    c.detector.mode = mode;
    return c;
}

} // namespace

TEST(Detector, MaxReportsTheStrongestTargetOnly)
{
    IfProcessor p(withMode(DetectorMode::Max));
    Detector d(p);
    std::mt19937 rng(2);
    const auto &t = d.detect(p.process(twoTargets(p, rng)));
    ASSERT_EQ(t.size(), 1u);
    EXPECT_NEAR(t[0].rangeM, 5.03, 0.02);
    EXPECT_NEAR(t[0].levelDb, -12.0, 0.5);
}

TEST(Detector, ThresholdReportsPeaksAboveIt)
{
    RadarConfig c = withMode(DetectorMode::Threshold);
    c.detector.thresholdDb = -40;
    IfProcessor p(c);
    Detector d(p);
    std::mt19937 rng(2);
    const auto &t = d.detect(p.process(twoTargets(p, rng)));
    ASSERT_EQ(t.size(), 2u);
    EXPECT_NEAR(t[0].rangeM, 5.03, 0.02);
    EXPECT_NEAR(t[1].rangeM, 11.4, 0.02);
    EXPECT_NEAR(t[1].levelDb, -26.0, 0.5);
    c.detector.thresholdDb = -20; // now only the strong one
    IfProcessor p2(c);
    Detector d2(p2);
    EXPECT_EQ(d2.detect(p2.process(twoTargets(p2, rng))).size(), 1u);
}

TEST(Detector, CfarFindsBothTargetsAndNothingElse)
{
    for (CfarKind kind : {CfarKind::CellAveraging, CfarKind::OrderedStatistic}) {
        RadarConfig c = withMode(DetectorMode::Cfar);
        c.detector.cfarKind = kind;
        c.detector.falseAlarmProbability = 1e-6;
        IfProcessor p(c);
        Detector d(p);
        std::mt19937 rng(4);
        for (int frame = 0; frame < 20; ++frame) {
            const auto &t = d.detect(p.process(twoTargets(p, rng, 20.0)));
            ASSERT_EQ(t.size(), 2u) << toString(kind) << " frame " << frame;
            EXPECT_NEAR(t[0].rangeM, 5.03, 0.03);
            EXPECT_NEAR(t[1].rangeM, 11.4, 0.05);
            EXPECT_GT(t[1].snrDb, 15.0);
        }
    }
}

TEST(Detector, BandOnlyIgnoresEchoesOutsideTheIfBand)
{
    RadarConfig c = withMode(DetectorMode::Max);
    IfProcessor p(c);
    Detector d(p);
    std::mt19937 rng(2);
    // A strong 600 Hz tone (0.47 m, below the 1 kHz edge) and a weak in-band one.
    const auto codes = makeCapture(288, p.derived().sampleRateHz, {{600, 1500, 0}, {9000, 200, 0}}, 1.0, rng);
    const auto &t = d.detect(p.process(codes));
    ASSERT_EQ(t.size(), 1u);
    EXPECT_NEAR(t[0].bin * p.derived().binHz, 9000, 20);
    c.detector.bandOnly = false;
    IfProcessor p2(c);
    Detector d2(p2);
    EXPECT_NEAR(d2.detect(p2.process(codes))[0].bin * p2.derived().binHz, 600, 60);
}

TEST(SignalChain, TriangleTargetGivesRangeAndRadialSpeed)
{
    RadarConfig c;
    c.dds.pattern = SweepPattern::Triangle;
    c.processing.ramps = RampProcessing::PerRamp;
    c.processing.window = WindowKind::Hann;
    c.processing.padding = 4;
    c.adc.samples = 384;
    SignalChain chain(c);
    const DerivedParams &d = chain.derived();
    const double range = 6.0, speed = 1.5; // approaching
    const double shift = rangeShiftPerSpeed(d) * speed;
    std::vector<std::int16_t> codes(384);
    for (int n = 0; n < 384; ++n) {
        const int ramp = static_cast<int>(n / d.samplesPerRamp);
        const double r = ramp % 2 == 0 ? range - shift : range + shift;
        codes[n] = static_cast<std::int16_t>(std::lround(600 * std::cos(2 * 3.141592653589793 * r / d.rangePerHzM * n / d.sampleRateHz)));
    }
    const auto result = chain.run(codes);
    ASSERT_FALSE(result.moving.empty());
    EXPECT_NEAR(result.moving[0].rangeM, range, 0.05);
    EXPECT_NEAR(result.moving[0].radialSpeedMps, speed, 0.2);
}
