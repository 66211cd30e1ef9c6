// Derived physics against the closed-form values of thesis chapters 3-4 and protocol.md.
#include "derivedparams.h"
#include "physics.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace radar;

TEST(DerivedParams, ThesisBestCombinationGivesTheThesisFigures)
{
    const DerivedParams d = derive(RadarConfig{});
    EXPECT_EQ(d.step, 80);
    EXPECT_NEAR(d.binM, 0.201, 0.0005);       // 20.1 cm bins
    EXPECT_NEAR(d.rangeMinM, 0.79, 0.005);    // 1 kHz band edge
    EXPECT_NEAR(d.rangeMaxM, 25.1, 0.05);     // 32 kHz band edge, below Nyquist
    EXPECT_NEAR(d.rampsPerCapture, 3.0, 0.05);
    EXPECT_TRUE(d.wholeRamps);
    EXPECT_TRUE(d.warnings.empty());
    EXPECT_EQ(d.fftLength, 288);
    EXPECT_EQ(d.binCount, 145);
}

TEST(DerivedParams, EachValueFollowsItsFormula)
{
    RadarConfig c;
    c.dds.slope = 200;
    c.dds.nincr = 1000;
    c.dds.bandwidthHz = 200e6;
    c.dds.fstart = 3935000;
    c.adc.divider = 5;
    c.adc.samples = 500;
    c.processing.padding = 4;
    const DerivedParams d = derive(c);
    const int step = static_cast<int>(std::lround(200e6 / (1000 * 6103.515625)));
    EXPECT_EQ(d.step, step);
    const double bw = 1000 * step * 6103.515625;
    const double t = 1000 * 200 * 20e-9;
    const double fs = 590000.0 / 5;
    EXPECT_DOUBLE_EQ(d.bandwidthHz, bw);
    EXPECT_DOUBLE_EQ(d.sweepS, t);
    EXPECT_DOUBLE_EQ(d.startHz, 3935000 * 6103.515625);
    EXPECT_DOUBLE_EQ(d.carrierHz, 3935000 * 6103.515625 + bw / 2);
    EXPECT_DOUBLE_EQ(d.sampleRateHz, fs);
    EXPECT_EQ(d.fftLength, 2000);
    EXPECT_DOUBLE_EQ(d.binHz, fs / 2000);
    const double perHz = 299792458.0 * t / (2 * bw);
    EXPECT_DOUBLE_EQ(d.rangePerHzM, perHz);
    EXPECT_DOUBLE_EQ(d.binM, fs / 2000 * perHz);
    EXPECT_DOUBLE_EQ(d.rangeResolutionM, 299792458.0 / (2 * bw));
    EXPECT_DOUBLE_EQ(d.rangeMinM, 1000 * perHz);
    EXPECT_DOUBLE_EQ(d.rangeMaxM, 32000 * perHz); // Nyquist 59 kHz is above the band edge
    EXPECT_DOUBLE_EQ(d.unambiguousRangeM, 299792458.0 * t / 2);
    EXPECT_DOUBLE_EQ(d.captureS, 500 / fs);
    EXPECT_DOUBLE_EQ(d.samplesPerRamp, t * fs);
    EXPECT_DOUBLE_EQ(d.rampsPerCapture, (500 / fs) / t);
    EXPECT_DOUBLE_EQ(d.framePeriodS, 500 / fs + kAcquisitionOverheadS);
}

TEST(DerivedParams, RangeResolutionIsCOverTwoBandwidthWithoutPadding)
{
    // With one whole sweep captured the bin is exactly the FMCW range resolution c / 2B.
    RadarConfig c;
    c.adc.divider = 8;
    const DerivedParams base = derive(c);
    c.adc.samples = static_cast<int>(std::lround(base.samplesPerRamp)); // one ramp
    const DerivedParams d = derive(c);
    const double captureOverSweep = d.captureS / d.sweepS;
    EXPECT_NEAR(d.binM, kSpeedOfLight / (2 * d.bandwidthHz) / captureOverSweep, 1e-12);
    EXPECT_NEAR(d.binM, kSpeedOfLight / (2 * d.bandwidthHz), 0.01 * d.binM);
}

TEST(DerivedParams, NyquistLimitsMaximumRangeWhenSampledSlowly)
{
    RadarConfig c;
    c.adc.divider = 32; // 18.4 ksps: Nyquist 9.2 kHz is below the 32 kHz band edge
    c.adc.samples = 72;
    const DerivedParams d = derive(c);
    EXPECT_DOUBLE_EQ(d.rangeMaxM, (590000.0 / 32 / 2) * d.rangePerHzM);
}

TEST(DerivedParams, WarnsWhenTheCaptureDoesNotHoldWholeRamps)
{
    RadarConfig c;
    c.adc.samples = 240; // 2.48 ramps
    const DerivedParams d = derive(c);
    EXPECT_FALSE(d.wholeRamps);
    ASSERT_EQ(d.warnings.size(), 1u);
    EXPECT_NE(d.warnings[0].find("2.48 ramps"), std::string::npos) << d.warnings[0];
}

TEST(DerivedParams, RealBandwidthFollowsStepRounding)
{
    RadarConfig c;
    c.dds.bandwidthHz = 101e6; // rounds to STEP 32
    const DerivedParams d = derive(c);
    EXPECT_EQ(d.step, 32);
    EXPECT_DOUBLE_EQ(d.bandwidthHz, 512 * 32 * 6103.515625);
}

TEST(DerivedParams, ModuleRateIsAbout250PerSecondForTheDefault)
{
    const DerivedParams d = derive(RadarConfig{});
    EXPECT_NEAR(d.frameRateHz, 250.0, 5.0);
}
