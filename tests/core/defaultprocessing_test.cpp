// Issue 12: per-ramp processing is the default, the thesis' whole capture a named preset, a
// capture without a whole ramp is processed whole instead of refused, and whole-capture
// detection finds a reflector between two comb lines (the 1.5 m miss) without reporting the
// comb's sidelobe lines.
#include "configjson.h"
#include "detector.h"
#include "ifprocessor.h"
#include "validation.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <numbers>
#include <random>

using namespace radar;

namespace {

// A beat tone as the module delivers it: every ramp restarts the sweep, so the tone's phase
// restarts with it (the comb of a whole capture), over a small noise floor.
std::vector<std::int16_t> rampTone(const RadarConfig &c, double rangeM, double amplitude, std::mt19937 &rng)
{
    const DerivedParams d = derive(c);
    const double f = rangeM / d.rangePerHzM;
    std::normal_distribution<double> noise(0.0, 1.0);
    std::vector<std::int16_t> codes(static_cast<std::size_t>(c.adc.samples));
    for (std::size_t n = 0; n < codes.size(); ++n) {
        const double t = std::fmod(static_cast<double>(n), d.samplesPerRamp) / d.sampleRateHz;
        codes[n] = static_cast<std::int16_t>(std::lround(amplitude * std::sin(2 * std::numbers::pi * f * t + 0.3) + noise(rng)));
    }
    return codes;
}

} // namespace

TEST(DefaultProcessing, IsPerRampAndTheThesisWholeCaptureIsAPreset)
{
    const RadarConfig c;
    EXPECT_EQ(c.processing.ramps, RampProcessing::PerRamp);
    EXPECT_EQ(toJson(c)["ramps"], "RAMP");
    RadarConfig thesis = thesisWholeCaptureConfig();
    EXPECT_EQ(thesis.processing.ramps, RampProcessing::WholeCapture);
    thesis.processing.ramps = RampProcessing::PerRamp;
    EXPECT_EQ(thesis, c) << "the preset differs from the default in the ramp processing only";
    // A configuration document without "ramps" (a preset file, a CONF:ALL) gets the default.
    RadarConfig out;
    ASSERT_TRUE(fromJson(nlohmann::json::parse(R"({"window":"HANN"})"), thesisWholeCaptureConfig(), out).empty());
    EXPECT_EQ(out.processing.ramps, RampProcessing::WholeCapture) << "keys left out keep the base's value";
    ASSERT_TRUE(fromJson(nlohmann::json::parse(R"({"window":"HANN"})"), RadarConfig{}, out).empty());
    EXPECT_EQ(out.processing.ramps, RampProcessing::PerRamp);
}

TEST(DefaultProcessing, ACaptureWithoutAWholeRampIsProcessedWholeNotRefused)
{
    // NINCR 4095 on the default makes a 10.5 ms sweep in a 3.9 ms capture: a value the
    // protocol allows must not be refused because of the per-ramp default.
    for (auto change : {+[](RadarConfig &c) { c.dds.nincr = 4095; }, +[](RadarConfig &c) { c.adc.samples = 48; },
                        +[](RadarConfig &c) { c.adc.divider = 512; c.adc.samples = 32; }}) {
        RadarConfig perRamp;
        change(perRamp);
        EXPECT_TRUE(validate(perRamp).empty()) << joinMessages(validate(perRamp));
        const DerivedParams d = derive(perRamp);
        EXPECT_FALSE(d.perRampFits);
        ASSERT_FALSE(d.warnings.empty());
        EXPECT_NE(d.warnings.back().find("so it is processed whole"), std::string::npos) << d.warnings.back();
        EXPECT_EQ(toJson(d)["per_ramp_fits"], false);
        RadarConfig whole = perRamp;
        whole.processing.ramps = RampProcessing::WholeCapture;
        IfProcessor a(perRamp), b(whole);
        EXPECT_FALSE(a.perRamp());
        std::mt19937 rng(5);
        const auto codes = rampTone(perRamp, 5.0, 500, rng);
        const std::vector<float> viaPerRamp = a.process(codes).db;
        EXPECT_EQ(viaPerRamp, b.process(codes).db);
    }
    const DerivedParams d = derive(RadarConfig{});
    EXPECT_TRUE(d.perRampFits);
    EXPECT_TRUE(toJson(d)["per_ramp_fits"].get<bool>());
    EXPECT_TRUE(IfProcessor(RadarConfig{}).perRamp());
}

TEST(DefaultProcessing, WholeCaptureFindsAReflectorBetweenTwoCombLinesOnce)
{
    // The thesis' configuration: 3 ramps per capture, comb lines 3 bins (0.6 m) apart. A
    // reflector halfway between two lines puts equal energy in both; with CFAR cells of the
    // capture's resolution each line sat in the other's training cells and neither was
    // detected (1.5 m in issue 12). Exactly one target within half a line spacing, none else.
    for (WindowKind w : {WindowKind::Rectangular, WindowKind::Hann}) {
        RadarConfig c = thesisWholeCaptureConfig();
        c.processing.window = w;
        IfProcessor p(c);
        Detector det(p);
        const DerivedParams &d = p.derived();
        const double line = d.fftLength / d.samplesPerRamp * d.binM; // comb spacing in metres
        std::mt19937 rng(11);
        for (double range : {1.5, 2.1, 3.3, 4.5, 1.0, 2.0, 5.9}) {
            const auto &targets = det.detect(p.process(rampTone(c, range, 400, rng)));
            ASSERT_EQ(targets.size(), 1u) << toString(w) << " at " << range << " m: " << targets.size() << " targets";
            EXPECT_LE(std::abs(targets[0].rangeM - range), 0.5 * line + 0.05) << toString(w) << " at " << range;
        }
    }
}

TEST(DefaultProcessing, PerRampFindsTheSameReflectorsWithoutTheStripes)
{
    // No comb: within a few centimetres where the whole capture is up to half a line (0.3 m)
    // off. The short ramp window leaves the near ranges a little bias from the tone's image.
    IfProcessor p{RadarConfig{}};
    Detector det(p);
    std::mt19937 rng(12);
    for (double range : {1.0, 1.5, 2.1, 2.7, 3.3, 4.5, 5.9}) {
        const auto &targets = det.detect(p.process(rampTone(p.config(), range, 400, rng)));
        ASSERT_FALSE(targets.empty()) << range;
        EXPECT_NEAR(targets[0].rangeM, range, 0.035) << range;
    }
}
