// The range statistics and the calibration fit against values computed by hand, and the
// per-frame estimators on tones processed by the core's chain.

#include "rangeanalysis.h"

#include "derivedparams.h"
#include "ifprocessor.h"
#include "physics.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace radar;
using namespace radar::characterization;

TEST(RangeAnalysis, ErrorStatsOfAKnownSet)
{
    // mean 0.05; rms sqrt(0.06/4) = 0.122474; std sqrt(0.015 - 0.0025) = 0.111803.
    const ErrorStats s = errorStats({0.1, -0.1, 0.2, 0.0});
    EXPECT_EQ(s.n, 4);
    EXPECT_NEAR(s.meanM, 0.05, 1e-12);
    EXPECT_NEAR(s.rmsM, std::sqrt(0.015), 1e-12);
    EXPECT_NEAR(s.stdM, std::sqrt(0.0125), 1e-12);
    EXPECT_EQ(errorStats({}).n, 0);
}

TEST(RangeAnalysis, LineFitExactAndWithKnownResiduals)
{
    const LinearFit exact = fitLine({1, 2, 3, 4, 5}, {1.05, 2.07, 3.09, 4.11, 5.13});
    ASSERT_TRUE(exact.ok);
    EXPECT_NEAR(exact.scale, 1.02, 1e-12);
    EXPECT_NEAR(exact.offsetM, 0.03, 1e-12);
    EXPECT_NEAR(exact.scaleStd, 0.0, 1e-9);
    // y = 2x + 1 + (+d, -d, +d, -d) at x = 0..3. By hand: slope 2 - 0.4d, offset 1 + 0.6d,
    // residuals (0.4, -1.2, 1.2, -0.4)d, s^2 = 3.2d^2 / 2, Sxx = 5: var(slope) = s^2 / Sxx,
    // var(offset) = s^2 (1/n + mean(x)^2 / Sxx).
    const double d = 0.01;
    const LinearFit f = fitLine({0, 1, 2, 3}, {1 + d, 3 - d, 5 + d, 7 - d});
    ASSERT_TRUE(f.ok);
    EXPECT_NEAR(f.scale, 2 - 0.4 * d, 1e-12);
    EXPECT_NEAR(f.offsetM, 1 + 0.6 * d, 1e-12);
    EXPECT_NEAR(f.scaleStd, std::sqrt(1.6 * d * d / 5), 1e-12);
    EXPECT_NEAR(f.offsetStdM, std::sqrt(1.6 * d * d * (0.25 + 2.25 / 5)), 1e-12);
    EXPECT_EQ(f.n, 4);
}

TEST(RangeAnalysis, LineFitRefusesTooFewOrDegeneratePoints)
{
    EXPECT_FALSE(fitLine({1, 2}, {1, 2}).ok);
    EXPECT_FALSE(fitLine({2, 2, 2}, {1, 2, 3}).ok);
}

TEST(RangeAnalysis, HistogramBins)
{
    const Histogram h = histogram({0.001, 0.004, 0.011, -0.002}, 0.005);
    EXPECT_NEAR(h.fromM, -0.005, 1e-15);
    EXPECT_EQ(h.counts, (std::vector<int>{1, 2, 0, 1}));
}

namespace {

// One frame: a tone at `rangeM` through the core's chain.
Frame toneFrame(const RadarConfig &config, double rangeM, std::uint64_t seq)
{
    const DerivedParams d = derive(config);
    IfProcessor p(config);
    const double f = rangeM / d.rangePerHzM;
    std::vector<std::int16_t> codes(static_cast<std::size_t>(config.adc.samples));
    for (std::size_t n = 0; n < codes.size(); ++n)
        codes[n] = static_cast<std::int16_t>(std::lround(1000.0 * std::sin(2 * 3.14159265358979323846 * f * n / d.sampleRateHz + 0.3)));
    const Spectrum &s = p.process(codes);
    Frame fr;
    fr.seq = seq;
    fr.kind = FrameKind::Spectrum;
    fr.spectrumDb = s.db;
    return fr;
}

} // namespace

TEST(RangeAnalysis, MaxBinAndRefinedEstimatesOfTones)
{
    RadarConfig config;
    config.processing.ramps = RampProcessing::PerRamp;
    config.processing.window = WindowKind::Hann;
    config.processing.padding = 4;
    const DerivedParams d = derive(config);
    RangeRun run;
    run.context.config = config;
    run.params.perStep = 1;
    std::uint64_t seq = 0;
    for (double r = 1.0; r <= 6.0; r += 0.137) {
        RangeRun::Step s;
        s.trueM = r;
        s.frames.push_back(toneFrame(config, r, ++seq));
        run.steps.push_back(s);
    }
    run.steps.front().trueM = d.rangeMinM * 0.5; // below the band edge: must not count
    const RangeReport rep = analyseRange(run);
    EXPECT_NEAR(rep.minValidM, d.rangeMinM, 1e-12);
    ASSERT_EQ(rep.steps.size(), run.steps.size());
    EXPECT_EQ(rep.error.n, static_cast<int>(run.steps.size()) - 1);
    for (std::size_t i = 1; i < rep.steps.size(); ++i) {
        ASSERT_EQ(rep.steps[i].measuredM.size(), 1u);
        EXPECT_LE(std::abs(rep.steps[i].measuredM[0] - run.steps[i].trueM), d.binM / 2 + 1e-9) << run.steps[i].trueM;
        EXPECT_NEAR(rep.steps[i].refinedM[0], run.steps[i].trueM, 0.01) << run.steps[i].trueM;
    }
    EXPECT_LT(rep.refinedError.rmsM, rep.error.rmsM);
    ASSERT_TRUE(rep.fit.ok);
    EXPECT_NEAR(rep.fit.scale, 1.0, 0.01);
}
