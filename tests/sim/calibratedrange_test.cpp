// Issue 12, the range calibration applied by the chain: a simulated reflector at known true
// ranges, its IF frames through core's SpectrumPipeline with a calibration of scale 1.02 and
// offset 0.05 m, is reported at (R - 0.05) / 1.02 within the refined estimator's tolerance, while
// the spectrum and the target's bin stay the radar's.

#include "simtestsupport.h"

#include "rangecalibration.h"
#include "spectrumpipeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

using namespace radar;
using namespace radar::sim;

namespace {

// The target nearest `rangeM`, if within 0.5 m (the wall behind the reflector is stronger).
const Target *nearest(const std::vector<Target> &targets, double rangeM)
{
    const auto distance = [rangeM](const Target &t) { return std::abs(t.rangeM - rangeM); };
    const auto it = std::min_element(targets.begin(), targets.end(),
                                     [&](const Target &a, const Target &b) { return distance(a) < distance(b); });
    return it != targets.end() && distance(*it) < 0.5 ? &*it : nullptr;
}

} // namespace

TEST(CalibratedRange, ReflectorIsReportedAtTheCalibrationsInverseOfItsTrueRange)
{
    Scene scene;
    std::string error;
    ASSERT_TRUE(loadSceneFile(test::projectScene("lab-reflector.json"), scene, error)) << error;
    Simulator sim(scene);
    const RadarConfig config; // per ramp, the default
    SpectrumPipeline pipeline;
    ASSERT_TRUE(pipeline.addConfig(1, config, error)) << error;
    RangeCalibration c;
    c.scale = 1.02;
    c.offsetM = 0.05;
    const DerivedParams d = derive(config);
    Frame frame;
    frame.configId = 1;
    double sumSqRaw = 0, sumSqCal = 0;
    int n = 0;
    for (double r = 1.2; r <= 6.0 + 1e-9; r += 0.4) {
        SensorState state = sim.initialState();
        state.x = scene.reflectors.front().position[0] - r;
        sim.acquire(config, d, 0.0, state, frame.ifCodes);
        SpectrumPipeline::Result result;
        pipeline.setRangeCalibration(std::nullopt);
        ASSERT_TRUE(pipeline.process(frame, result));
        const Target *raw = nearest(pipeline.detect(result), r);
        ASSERT_NE(raw, nullptr) << r;
        const Target rawCopy = *raw;
        pipeline.setRangeCalibration(c);
        ASSERT_TRUE(pipeline.process(frame, result));
        const Target *cal = nearest(pipeline.detect(result), (r - 0.05) / 1.02);
        ASSERT_NE(cal, nullptr) << r;
        // Within the refined estimator's tolerance of the closed form: 2 cm RMS over the band
        // (below), 4 cm at any one range (3 cm at 1.2 m, near the band edge).
        EXPECT_NEAR(cal->rangeM, (r - 0.05) / 1.02, 0.04) << "true range " << r;
        EXPECT_NEAR(cal->rangeM, c.apply(rawCopy.rangeM), 1e-12);
        EXPECT_DOUBLE_EQ(cal->bin, rawCopy.bin) << "raw bins stay raw";
        EXPECT_NEAR(cal->bin * result.binM, r, 0.04);
        sumSqRaw += (rawCopy.rangeM - r) * (rawCopy.rangeM - r);
        sumSqCal += (cal->rangeM - (r - 0.05) / 1.02) * (cal->rangeM - (r - 0.05) / 1.02);
        ++n;
    }
    RecordProperty("raw_rms_m", std::to_string(std::sqrt(sumSqRaw / n)));
    EXPECT_LT(std::sqrt(sumSqCal / n), 0.02);
}
