// Ground truth (Simulator::visibleEchoes) and the geometry behind it: ranges, occlusion,
// multipath, sensor pose, the sample, the elevation options.

#include "calibration.h"
#include "echomodel.h"
#include "physics.h"
#include "simtestsupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace radar;
using namespace radar::sim;

namespace {

const Echo *find(const std::vector<Echo> &echoes, EchoKind kind, int source = -2)
{
    for (const Echo &e : echoes)
        if (e.kind == kind && (source == -2 || e.source == source))
            return &e;
    return nullptr;
}

} // namespace

TEST(GroundTruth, LabReflectorSceneSeesReflectorAndWall)
{
    Scene s;
    std::string error;
    ASSERT_TRUE(loadSceneFile(test::projectScene("lab-reflector.json"), s, error)) << error;
    const Simulator sim(s);
    const RadarConfig config;
    const auto echoes = sim.visibleEchoes(config, derive(config), 0.0, sim.initialState());
    const Echo *reflector = find(echoes, EchoKind::Reflector, 0);
    const Echo *wall = find(echoes, EchoKind::Surface, 0);
    ASSERT_NE(reflector, nullptr);
    ASSERT_NE(wall, nullptr);
    EXPECT_NEAR(reflector->rangeM, 3.0, 1e-9);
    EXPECT_NEAR(wall->rangeM, 12.0, 1e-9);
    EXPECT_NEAR(wall->x, 12.0, 1e-9);
    // Both well above the -75 dB noise floor; the reflector at 3 m is inside the AGC's
    // compensated range and reads about the reference level of -20 dBFS.
    EXPECT_NEAR(reflector->levelDb, -20.0, 1.5);
    EXPECT_GT(wall->levelDb, -60.0);
}

TEST(GroundTruth, ExpectedLevelMatchesThePerRampSpectrum)
{
    RadarConfig config;
    config.processing.ramps = RampProcessing::PerRamp;
    config.processing.padding = 8;
    SignalChain chain(config);
    Scene s = test::emptyScene();
    s.sensor.noiseFloorDb = -120;
    s.reflectors.push_back(test::reflectorAt(9.0, 1.0));
    Simulator sim(s);
    SensorState st = sim.initialState();
    st.headingDeg = std::atan2(1.0, 9.0) * 180.0 / kPi + 6.0; // 6 deg off boresight
    const auto echoes = sim.visibleEchoes(config, chain.derived(), 0.0, st);
    ASSERT_EQ(echoes.size(), 1u);
    std::vector<std::int16_t> codes;
    sim.acquire(config, chain.derived(), 0.0, st, codes);
    const auto result = chain.run(codes);
    ASSERT_FALSE(result.targets->empty());
    EXPECT_NEAR(result.targets->front().rangeM, echoes[0].rangeM, 0.03);
    EXPECT_NEAR(result.targets->front().levelDb, echoes[0].levelDb, 1.0);
}

TEST(GroundTruth, OcclusionAppliesTheCalibratedTransmission)
{
    const RadarConfig config = thesisWholeCaptureConfig(); // Table 6.1 was measured that way
    const DerivedParams d = derive(config);
    Scene open = test::emptyScene();
    open.reflectors.push_back(test::reflectorAt(6.0, 0.0));
    Scene walled = open;
    walled.walls.push_back({{4.0, -3.0}, {4.0, 3.0}, "brick", {0.0, 3.0}});
    Scene low = open;
    low.walls.push_back({{4.0, -3.0}, {4.0, 3.0}, "brick", {0.0, 1.0}}); // below the path
    const Simulator a(open), b(walled), c(low);
    auto amplitude = [&](const Simulator &sim) {
        const auto echoes = sim.visibleEchoes(config, d, 0, sim.initialState());
        const Echo *e = find(echoes, EchoKind::Reflector);
        return e ? e->amplitude : 0.0;
    };
    const double free = amplitude(a), through = amplitude(b), over = amplitude(c);
    const EchoModel model(walled);
    IfSynthesizer synth(config, d);
    const MaterialFactors f = calibrateMaterials(model, walled.sampleDistanceM, config, d, synth);
    EXPECT_NEAR(through / free, f.transmit[static_cast<std::size_t>(model.materialIndex("brick"))], 1e-12);
    EXPECT_NEAR(20.0 * std::log10(through / free), -8.347, 1.0);
    EXPECT_DOUBLE_EQ(over, free);
}

TEST(GroundTruth, CeilingGhostOfAReflectorBesideTheSensor)
{
    // Thesis 6.3.2 / Fig. 6.13: a reflector next to the sensor seen via the concrete surface it
    // faces, as a false target at the mirror image's range.
    Scene s;
    std::string error;
    ASSERT_TRUE(loadSceneFile(test::projectScene("ceiling-ghost.json"), s, error)) << error;
    Simulator sim(s);
    RadarConfig config;
    config.processing.ramps = RampProcessing::PerRamp;
    config.processing.window = WindowKind::Hann;
    config.processing.padding = 4;
    // A fixed threshold: the CA-CFAR's training cells would put the strong ghost into the
    // surface's noise estimate (masking), which is the detector's business, not the scene's.
    config.detector.mode = DetectorMode::Threshold;
    config.detector.thresholdDb = -40.0;
    SignalChain chain(config);
    const auto echoes = sim.visibleEchoes(config, chain.derived(), 0.0, sim.initialState());
    const Echo *ghost = find(echoes, EchoKind::Multipath, 0);
    ASSERT_NE(ghost, nullptr);
    const double imageRange = std::hypot(8.0 - 0.5, 0.8);
    EXPECT_NEAR(ghost->rangeM, imageRange, 1e-9);
    std::vector<std::int16_t> codes;
    sim.acquire(config, chain.derived(), 0.0, sim.initialState(), codes);
    const auto result = chain.run(codes);
    const auto near = [&](double r) {
        return std::any_of(result.targets->begin(), result.targets->end(), [&](const Target &t) { return std::abs(t.rangeM - r) < 0.15; });
    };
    EXPECT_TRUE(near(4.0));        // the true target: the surface
    EXPECT_TRUE(near(imageRange)); // the false one behind it
    // Without a strong reflector there is no ghost.
    s.reflectors[0].rcsDbsm = -10.0;
    Simulator weak(s);
    EXPECT_EQ(find(weak.visibleEchoes(config, chain.derived(), 0.0, weak.initialState()), EchoKind::Multipath), nullptr);
}

TEST(GroundTruth, PoseStageAndSampleMoveWhatIsSeen)
{
    const RadarConfig config;
    const DerivedParams d = derive(config);
    Scene s = test::emptyScene();
    s.reflectors.push_back(test::reflectorAt(0.0, 5.0));
    Simulator sim(s);
    SensorState st;
    st.headingDeg = 80.0;
    st.sweeperDeg = 5.0;
    st.panDeg = 5.0; // boresight 90 deg: straight at it
    st.stageM = 0.5; // moved 0.5 m towards it
    auto reflectorLevel = [&](const SensorState &state, double *range = nullptr) {
        const auto echoes = sim.visibleEchoes(config, d, 0, state);
        const Echo *e = find(echoes, EchoKind::Reflector);
        if (range)
            *range = e ? e->rangeM : -1;
        return e ? e->levelDb : -400.0;
    };
    double range = 0;
    const double onAxis = reflectorLevel(st, &range);
    EXPECT_NEAR(range, 4.5, 1e-9);
    st.stageM = 0.0; // the stage moves along the boresight: keep the range for the pan check
    const double onAxis5 = reflectorLevel(st);
    st.panDeg = 18.0; // 13 deg off: half the two-way power
    EXPECT_NEAR(reflectorLevel(st), onAxis5 - 3.0103, 0.01);
    st.panDeg = 185.0; // facing away: nothing
    EXPECT_EQ(reflectorLevel(st), -400.0);
    st.panDeg = 5.0;
    st.sampleMaterial = "glass";
    const auto withSample = sim.visibleEchoes(config, d, 0, st);
    const Echo *sample = find(withSample, EchoKind::Sample);
    ASSERT_NE(sample, nullptr);
    EXPECT_NEAR(sample->rangeM, s.sampleDistanceM, 1e-9);
    ASSERT_NE(find(withSample, EchoKind::Reflector), nullptr);
    EXPECT_LT(find(withSample, EchoKind::Reflector)->levelDb, onAxis - 2.0);
}

TEST(GroundTruth, GaussianElevationOption)
{
    const RadarConfig config;
    const DerivedParams d = derive(config);
    Scene s = test::emptyScene();
    s.sensor.lambdaElevation = false;
    s.sensor.elevationHpbwDeg = 20.0;
    s.reflectors.push_back(test::reflectorAt(4.0, 0.0));
    Simulator sim(s);
    SensorState st = sim.initialState();
    auto level = [&]() {
        const auto echoes = sim.visibleEchoes(config, d, 0, st);
        const Echo *e = find(echoes, EchoKind::Reflector);
        return e ? e->levelDb : -400.0;
    };
    const double on = level();
    st.tiltDeg = 10.0;
    EXPECT_NEAR(level(), on - 3.0103, 0.01);
    st.tiltDeg = 14.5; // a lambda sidelobe peak, but nothing special for a Gaussian
    EXPECT_LT(level(), on - 6.0);
}

TEST(GroundTruth, DefaultSceneDriveSeesTheRoomChange)
{
    Scene s;
    std::string error;
    ASSERT_TRUE(loadSceneFile(test::projectScene("default.json"), s, error)) << error;
    ASSERT_FALSE(s.movers.empty());
    ASSERT_TRUE(s.trajectory && s.trajectory->sweeper);
    Simulator sim(s);
    const RadarConfig config;
    const DerivedParams d = derive(config);
    int withMover = 0, distinct = 0;
    double lastNearest = -1;
    for (double t = 0; t < sim.trajectoryDuration(); t += 0.5) {
        const auto echoes = sim.visibleEchoes(config, d, t, sim.trajectoryState(t, sim.initialState()));
        ASSERT_FALSE(echoes.empty()) << t;
        withMover += find(echoes, EchoKind::Mover) != nullptr;
        const auto strongest = std::max_element(echoes.begin(), echoes.end(), [](const Echo &a, const Echo &b) { return a.levelDb < b.levelDb; });
        distinct += std::abs(strongest->rangeM - lastNearest) > 0.05;
        lastNearest = strongest->rangeM;
    }
    EXPECT_GT(withMover, 0);
    EXPECT_GT(distinct, 20); // the sweeping sensor keeps seeing other things
}
