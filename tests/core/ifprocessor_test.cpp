// IF processing against closed-form expectations: a tone lands in its bin for every window and
// padding, a full-scale sine reads 0 dBFS, ramps are handled as the thesis describes.
#include "ifprocessor.h"
#include "synthetictone.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>

using namespace radar;
using radar::test::makeCapture;
using radar::test::Tone;

namespace {

int peakBin(const Spectrum &s)
{
    return static_cast<int>(std::max_element(s.db.begin() + 1, s.db.end()) - s.db.begin());
}

class ToneInBin : public ::testing::TestWithParam<std::tuple<WindowKind, int>> {};

} // namespace

TEST_P(ToneInBin, PeaksAtTheNearestBin)
{
    // The whole capture's bin grid (per-ramp segments are shorter, their lines wider).
    RadarConfig c;
    c.processing.ramps = RampProcessing::WholeCapture;
    c.processing.window = std::get<0>(GetParam());
    c.processing.padding = std::get<1>(GetParam());
    IfProcessor p(c);
    const DerivedParams &d = p.derived();
    std::mt19937 rng(1);
    for (double f : {3100.0, 7777.0, 12345.6, 20000.0, 31000.0}) {
        const Spectrum &s = p.process(makeCapture(c.adc.samples, d.sampleRateHz, {{f, 1500, 0.3}}, 0.0, rng));
        EXPECT_EQ(peakBin(s), std::lround(f / d.binHz)) << "f=" << f;
        EXPECT_EQ(s.db.size(), static_cast<std::size_t>(d.binCount));
    }
}

INSTANTIATE_TEST_SUITE_P(
    EveryWindowAndPadding, ToneInBin,
    ::testing::Combine(::testing::Values(WindowKind::Rectangular, WindowKind::Hann, WindowKind::Hamming, WindowKind::Blackman),
                       ::testing::Values(1, 2, 4, 8, 16)));

TEST(IfProcessor, FullScaleSineAtABinCentreReadsZeroDbfs)
{
    for (WindowKind w : {WindowKind::Rectangular, WindowKind::Hann, WindowKind::Hamming, WindowKind::Blackman}) {
        for (int pad : {1, 4}) {
            RadarConfig c;
            c.processing.window = w;
            c.processing.padding = pad;
            IfProcessor p(c);
            std::mt19937 rng(1);
            const double f = 40 * p.derived().binHz * pad; // bin 40 of the unpadded grid
            const Spectrum &s = p.process(makeCapture(c.adc.samples, p.derived().sampleRateHz, {{f, 2047, 0.0}}, 0.0, rng));
            EXPECT_NEAR(s.db[40 * pad], 0.0, 0.05) << toString(w) << " pad " << pad;
            EXPECT_NEAR(10 * std::log10(s.power[40 * pad]), s.db[40 * pad], 1e-3);
        }
    }
}

TEST(IfProcessor, RangeAxisAndBandEdges)
{
    IfProcessor p{RadarConfig{}};
    const auto axis = p.rangeAxis();
    ASSERT_EQ(axis.size(), 145u);
    EXPECT_NEAR(axis[10], 10 * 0.20125, 1e-3);
    const Spectrum &s = p.process(std::vector<std::int16_t>(288, 0));
    EXPECT_EQ(s.firstBandBin, 4);   // 1 kHz / 256.08 Hz = 3.9
    EXPECT_EQ(s.lastBandBin, 124);  // 32 kHz / 256.08 Hz = 124.96
    EXPECT_LT(s.db[50], -250.0);    // silence
}

TEST(IfProcessor, RemovesDc)
{
    IfProcessor p{RadarConfig{}};
    std::mt19937 rng(1);
    auto codes = makeCapture(288, p.derived().sampleRateHz, {{10000, 500, 0.0}}, 0.0, rng);
    for (auto &c : codes)
        c = static_cast<std::int16_t>(c + 700);
    const Spectrum &s = p.process(codes);
    EXPECT_LT(s.db[0], -100.0);
    EXPECT_LT(s.db[1], s.db[peakBin(s)] - 30.0);
}

TEST(IfProcessor, ShortCaptureIsZeroFilled)
{
    IfProcessor p{RadarConfig{}};
    const Spectrum &s = p.process(std::vector<std::int16_t>(10, 100));
    EXPECT_EQ(s.db.size(), 145u);
}

TEST(IfProcessor, PerRampDropsTheTransitionsThatWholeCaptureKeeps)
{
    // A tone plus a spike at each ramp start (the invalid transition of thesis 3.4.1): the
    // per-ramp spectrum keeps the tone and loses the spikes' broadband floor.
    RadarConfig whole;
    whole.processing.ramps = RampProcessing::WholeCapture;
    whole.processing.window = WindowKind::Hann;
    RadarConfig perRamp = whole;
    perRamp.processing.ramps = RampProcessing::PerRamp;
    IfProcessor a(whole), b(perRamp);
    const DerivedParams &d = a.derived();
    std::mt19937 rng(3);
    auto codes = makeCapture(288, d.sampleRateHz, {{10000, 800, 0.0}}, 0.0, rng);
    for (int r = 0; r < 3; ++r) {
        const long start = std::lround(r * d.samplesPerRamp);
        for (int k = 0; k < d.transitionSamples; ++k)
            codes[start + k] = 2000;
    }
    const Spectrum &sa = a.process(codes);
    const Spectrum &sb = b.process(codes);
    const int tone = std::lround(10000 / d.binHz);
    EXPECT_EQ(peakBin(sb), tone);
    auto floorAt = [&](const Spectrum &s) { return s.db[90]; }; // far from the tone
    EXPECT_LT(floorAt(sb), floorAt(sa) - 20.0);
    EXPECT_NEAR(sb.db[tone], sa.db[tone], 3.0); // levels stay comparable in dBFS
    EXPECT_TRUE(sb.bins.empty());
    EXPECT_EQ(b.windowLength(), static_cast<int>(std::floor(d.samplesPerRamp)) - d.transitionSamples);
}

TEST(IfProcessor, TriangleKeepsUpAndDownSweepsApart)
{
    RadarConfig c;
    c.dds.pattern = SweepPattern::Triangle;
    c.processing.ramps = RampProcessing::PerRamp;
    c.adc.samples = 384; // four sweeps: up, down, up, down
    IfProcessor p(c);
    const DerivedParams &d = p.derived();
    std::mt19937 rng(3);
    // Up-sweeps carry 8 kHz, down-sweeps 9 kHz (a mover's Doppler pulls them apart).
    std::vector<std::int16_t> codes(384);
    for (int n = 0; n < 384; ++n) {
        const int ramp = static_cast<int>(n / d.samplesPerRamp);
        const double f = ramp % 2 == 0 ? 8000 : 9000;
        codes[n] = static_cast<std::int16_t>(std::lround(700 * std::cos(2 * std::numbers::pi * f * n / d.sampleRateHz)));
    }
    p.process(codes);
    ASSERT_FALSE(p.upSweep().db.empty());
    EXPECT_EQ(peakBin(p.upSweep()), std::lround(8000 / d.binHz));
    EXPECT_EQ(peakBin(p.downSweep()), std::lround(9000 / d.binHz));
}
