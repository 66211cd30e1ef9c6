// Issue 12, "the default configuration must be accurate": end to end through the simulator and
// the core's chain, a reflector stepped along the boresight and a glass pane, under the default
// configuration (per ramp) and under the thesis' whole-capture preset.

#include "simtestsupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace radar;
using namespace radar::sim;

namespace {

struct SweepResult {
    double rmsM = 0;
    int steps = 0;
    std::string missed; // true ranges without a target within 0.5 m
};

// The target nearest the true range, if one lies within 0.5 m (the wall behind is stronger, so
// "the strongest target" would be the wall).
const Target *nearest(const std::vector<Target> &targets, double rangeM)
{
    const Target *best = nullptr;
    for (const Target &t : targets)
        if (std::abs(t.rangeM - rangeM) < 0.5 && (!best || std::abs(t.rangeM - rangeM) < std::abs(best->rangeM - rangeM)))
            best = &t;
    return best;
}

// lab-reflector.json: a corner reflector 3 m ahead; the sensor steps back so that the reflector
// is 1.0 to 6.4 m away, one acquisition per step.
SweepResult rangeSweep(const RadarConfig &config, double stepM)
{
    Scene scene;
    std::string error;
    EXPECT_TRUE(loadSceneFile(test::projectScene("lab-reflector.json"), scene, error)) << error;
    Simulator sim(scene);
    SignalChain chain(config);
    std::vector<std::int16_t> codes;
    SweepResult out;
    double sumSq = 0;
    for (int i = 0; 1.0 + i * stepM <= 6.4 + 1e-9; ++i) {
        const double range = 1.0 + i * stepM;
        SensorState state = sim.initialState();
        state.x = scene.reflectors.front().position[0] - range;
        sim.acquire(config, chain.derived(), 0.0, state, codes);
        const Target *t = nearest(*chain.run(codes).targets, range);
        ++out.steps;
        if (!t) {
            out.missed += std::to_string(range).substr(0, 4) + " ";
            continue;
        }
        sumSq += (t->rangeM - range) * (t->rangeM - range);
    }
    out.rmsM = std::sqrt(sumSq / out.steps);
    return out;
}

} // namespace

TEST(DefaultAccuracy, ReflectorFrom1To6MetresWithinTwoCentimetresRms)
{
    const SweepResult r = rangeSweep(RadarConfig{}, 0.05);
    RecordProperty("range_rms_m", std::to_string(r.rmsM));
    EXPECT_EQ(r.missed, "") << "every step detected";
    EXPECT_LT(r.rmsM, 0.02);
}

TEST(DefaultAccuracy, ThesisWholeCapturePresetKeepsItsStripesAndDetectsEveryStep)
{
    // The thesis' processing: errors of up to half a 0.6 m comb spacing, 18 cm RMS (the thesis
    // measured 19 cm), and, since the comb-aware detection, no reflector missed (1.5 m was).
    const SweepResult r = rangeSweep(thesisWholeCaptureConfig(), 0.05);
    RecordProperty("range_rms_m", std::to_string(r.rmsM));
    EXPECT_EQ(r.missed, "") << "every step detected";
    EXPECT_GT(r.rmsM, 0.12);
    EXPECT_LT(r.rmsM, 0.25);
}

TEST(DefaultAccuracy, ReflectorAtOneAndAHalfMetresIsDetectedInBothModes)
{
    for (const RadarConfig &config : {RadarConfig{}, thesisWholeCaptureConfig()}) {
        for (WindowKind w : {WindowKind::Rectangular, WindowKind::Hann}) {
            RadarConfig c = config;
            c.processing.window = w;
            Scene scene;
            std::string error;
            ASSERT_TRUE(loadSceneFile(test::projectScene("lab-reflector.json"), scene, error)) << error;
            Simulator sim(scene);
            SignalChain chain(c);
            SensorState state = sim.initialState();
            state.x = scene.reflectors.front().position[0] - 1.5;
            std::vector<std::int16_t> codes;
            for (int frame = 0; frame < 5; ++frame) {
                sim.acquire(c, chain.derived(), 0.0, state, codes);
                const Target *t = nearest(*chain.run(codes).targets, 1.5);
                ASSERT_NE(t, nullptr) << toString(c.processing.ramps) << " " << toString(w) << " frame " << frame;
                EXPECT_NEAR(t->rangeM, 1.5, c.processing.ramps == RampProcessing::PerRamp ? 0.03 : 0.31);
            }
        }
    }
}

TEST(DefaultAccuracy, GlassPaneAt270IsReportedThere)
{
    // glass-pane.json: a glass sample across the beam 2.70 m ahead and nothing else. The
    // thesis' processing reports it at 2.40 m (issue 12), halfway between the 2.4 and 3.0 m
    // comb lines; per ramp at 2.70 m.
    Scene scene;
    std::string error;
    ASSERT_TRUE(loadSceneFile(test::projectScene("glass-pane.json"), scene, error)) << error;
    Simulator sim(scene);
    SensorState state = sim.initialState();
    state.sampleMaterial = "glass";
    std::vector<std::int16_t> codes;
    for (const RadarConfig &config : {RadarConfig{}, thesisWholeCaptureConfig()}) {
        SignalChain chain(config);
        for (int frame = 0; frame < 5; ++frame) {
            sim.acquire(config, chain.derived(), 0.0, state, codes);
            const std::vector<Target> &targets = *chain.run(codes).targets;
            ASSERT_FALSE(targets.empty()) << toString(config.processing.ramps) << " frame " << frame;
            const double reported = targets.front().rangeM;
            if (config.processing.ramps == RampProcessing::PerRamp)
                EXPECT_NEAR(reported, 2.70, 0.03) << "frame " << frame;
            else
                EXPECT_NEAR(reported, 2.40, 0.03) << "frame " << frame << ": the thesis' stripes";
        }
    }
}
