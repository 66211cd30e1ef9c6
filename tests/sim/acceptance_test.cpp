// Issue 3's acceptance criteria, each run through the core's chain (radar::SignalChain /
// IfProcessor) the way the workbench and the thesis' procedures use the sensor.

#include "geometry.h"
#include "ifprocessor.h"
#include "materialsrule.h"
#include "physics.h"
#include "simtestsupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace radar;
using namespace radar::sim;

namespace {

// The sensor's half-power width from a scan of levels (dB) at 1 deg steps from -40 deg:
// linear interpolation of the -3 dB crossings either side of the maximum.
double halfPowerWidth(const std::vector<double> &levels, double startDeg, double stepDeg)
{
    const auto peak = std::max_element(levels.begin(), levels.end());
    const double target = *peak - 10.0 * std::log10(2.0);
    const auto i0 = static_cast<std::size_t>(peak - levels.begin());
    double left = startDeg, right = startDeg + stepDeg * static_cast<double>(levels.size() - 1);
    for (std::size_t i = i0; i > 0; --i)
        if (levels[i - 1] < target) {
            left = startDeg + stepDeg * (static_cast<double>(i - 1) + (target - levels[i - 1]) / (levels[i] - levels[i - 1]));
            break;
        }
    for (std::size_t i = i0; i + 1 < levels.size(); ++i)
        if (levels[i + 1] < target) {
            right = startDeg + stepDeg * (static_cast<double>(i) + (levels[i] - target) / (levels[i] - levels[i + 1]));
            break;
        }
    return right - left;
}

RadarConfig perRampConfig()
{
    RadarConfig c;
    c.processing.ramps = RampProcessing::PerRamp;
    c.processing.window = WindowKind::Hann;
    c.processing.padding = 4;
    return c;
}

} // namespace

TEST(Acceptance, CornerReflectorRangeRmsBelow3cm)
{
    const RadarConfig config = perRampConfig();
    SignalChain chain(config);
    const DerivedParams d = chain.derived();
    std::vector<std::int16_t> codes;
    double sumSq = 0;
    int n = 0;
    for (double range = 1.0; range <= 20.0; range += 0.37) {
        Scene s = test::emptyScene();
        s.reflectors.push_back(test::reflectorAt(range, 0.0));
        Simulator sim(s);
        sim.acquire(config, d, 0.0, sim.initialState(), codes);
        const auto result = chain.run(codes);
        ASSERT_FALSE(result.targets->empty()) << range;
        const double err = result.targets->front().rangeM - range;
        EXPECT_LT(std::abs(err), 0.08) << "at " << range << " m";
        sumSq += err * err;
        ++n;
    }
    const double rms = std::sqrt(sumSq / n);
    RecordProperty("range_rms_m", std::to_string(rms));
    EXPECT_LT(rms, 0.03);
}

TEST(Acceptance, WholeCaptureShowsTheThesisStripes)
{
    // Thesis 6.1.2: the thesis configuration processed whole (its way) with a maximum detector
    // lands on the ramp-harmonic "stripes": errors of a fraction of a 0.6 m ramp resolution,
    // 19 cm standard deviation on the hardware. The simulator's ramps restart their phase the
    // same way, so it shows the same magnitude, not the per-ramp chain's millimetres.
    RadarConfig config = thesisWholeCaptureConfig();
    config.detector.mode = DetectorMode::Max;
    SignalChain chain(config);
    std::vector<std::int16_t> codes;
    double sumSq = 0;
    int n = 0;
    for (double range = 1.0; range <= 8.0; range += 0.05) {
        Scene s = test::emptyScene();
        s.reflectors.push_back(test::reflectorAt(range, 0.0));
        Simulator sim(s);
        sim.acquire(config, chain.derived(), 0.0, sim.initialState(), codes);
        const auto result = chain.run(codes);
        ASSERT_FALSE(result.targets->empty()) << range;
        const double err = result.targets->front().rangeM - range;
        sumSq += err * err;
        ++n;
    }
    const double rms = std::sqrt(sumSq / n);
    EXPECT_GT(rms, 0.08);
    EXPECT_LT(rms, 0.30);
}

TEST(Acceptance, PanScanGivesConfiguredAzimuthWidth)
{
    const RadarConfig config;
    const DerivedParams d = derive(config);
    for (double width : {26.0, 15.0}) {
        Scene s = test::emptyScene();
        s.sensor.azimuthHpbwDeg = width;
        s.reflectors.push_back(test::reflectorAt(4.0, 0.0));
        Simulator sim(s);
        std::vector<double> levels;
        for (int pan = -40; pan <= 40; ++pan) {
            SensorState st = sim.initialState();
            st.panDeg = pan;
            levels.push_back(test::meanLevelAt(sim, config, st, d.binOfRange(4.0), 3));
        }
        EXPECT_NEAR(halfPowerWidth(levels, -40.0, 1.0), width, 1.0) << width;
        EXPECT_LT(levels.front(), *std::max_element(levels.begin(), levels.end()) - 15.0);
    }
}

TEST(Acceptance, TiltScanShowsLambdaSidelobes)
{
    const RadarConfig config;
    const DerivedParams d = derive(config);
    Scene s = test::emptyScene();
    s.reflectors.push_back(test::reflectorAt(4.0, 0.0));
    Simulator sim(s);
    std::vector<double> levels;
    for (int tilt = -40; tilt <= 40; ++tilt) {
        SensorState st = sim.initialState();
        st.tiltDeg = tilt;
        levels.push_back(test::meanLevelAt(sim, config, st, d.binOfRange(4.0), 3));
    }
    const double main = levels[40];
    auto maxIn = [&](int fromDeg, int toDeg) {
        double m = -400;
        for (int t = fromDeg; t <= toDeg; ++t)
            m = std::max(m, levels[static_cast<std::size_t>(t + 40)]);
        return m;
    };
    auto minIn = [&](int fromDeg, int toDeg) {
        double m = 400;
        for (int t = fromDeg; t <= toDeg; ++t)
            m = std::min(m, levels[static_cast<std::size_t>(t + 40)]);
        return m;
    };
    EXPECT_DOUBLE_EQ(maxIn(-40, 40), maxIn(-3, 3)); // the main lobe is the strongest
    for (int sign : {-1, 1}) {
        const int a = sign < 0 ? -20 : 11, b = sign < 0 ? -11 : 20;   // first sidelobes
        const int c = sign < 0 ? -31 : 21, e = sign < 0 ? -21 : 31;   // second sidelobes
        EXPECT_NEAR(maxIn(a, b) - main, -1.0, 0.5) << sign;
        EXPECT_NEAR(maxIn(c, e) - main, -4.5, 0.5) << sign;
        // Nulls between the lobes, and nothing beyond the ~60 deg total height.
        EXPECT_LT(minIn(sign < 0 ? -11 : 7, sign < 0 ? -7 : 11), main - 10.0);
        EXPECT_LT(minIn(sign < 0 ? -22 : 18, sign < 0 ? -18 : 22), main - 10.0);
        EXPECT_LT(maxIn(sign < 0 ? -40 : 34, sign < 0 ? -34 : 40), main - 15.0);
    }
}

namespace {

struct Procedure {
    double transmittanceDb, reflectivityDb;
};

// Thesis 6.2.1: reflector at 5 m, sample across the beam at 3 m, 10 acquisitions averaged in
// power, the levels read by the characterization library's rules (materialsrule.h), which the
// simulator's calibration obeys.
std::vector<double> meanSpectrumDb(Simulator &sim, const RadarConfig &config, const SensorState &state, int count = 10)
{
    const DerivedParams d = derive(config);
    IfProcessor processor(config);
    std::vector<std::int16_t> codes;
    std::vector<double> power(static_cast<std::size_t>(d.binCount), 0.0);
    for (int i = 0; i < count; ++i) {
        sim.acquire(config, d, 0.0, state, codes);
        const Spectrum &s = processor.process(codes);
        for (std::size_t k = 0; k < power.size(); ++k)
            power[k] += s.power[k] / count;
    }
    for (double &p : power)
        p = 10.0 * std::log10(p);
    return power;
}

Procedure materialsProcedure(const Scene &bench, const std::string &material, const RadarConfig &config = {})
{
    const DerivedParams d = derive(config);
    Simulator sim(bench);
    SensorState air = sim.initialState();
    SensorState with = air;
    with.sampleMaterial = material;
    namespace ch = radar::characterization;
    const ch::MaterialsReference ref =
        ch::materialsReference(meanSpectrumDb(sim, config, air), d, ch::kMaterialsReflectorM, bench.sampleDistanceM);
    const std::vector<double> withSample = meanSpectrumDb(sim, config, with);
    return {ch::transmittanceDb(ref, withSample), ch::reflectivityDb(ref, withSample)};
}

} // namespace

TEST(Acceptance, MaterialsProcedureGivesBackTheTable)
{
    Scene bench;
    std::string error;
    ASSERT_TRUE(loadSceneFile(test::projectScene("materials-bench.json"), bench, error)) << error;
    bench.materials["painted-steel"] = Material{-9.0, -0.5, 20.0, -12.0};
    for (const auto &[name, m] : bench.materials) {
        const Procedure p = materialsProcedure(bench, name);
        EXPECT_NEAR(p.transmittanceDb, m.transmittanceDb, 0.5) << name;
        EXPECT_NEAR(p.reflectivityDb, m.reflectivityDb, 0.5) << name;
    }
}

TEST(Acceptance, MaterialsProcedureHoldsForOtherConfigurations)
{
    // The calibration is per configuration: 5 ramps (the thesis' beam measurement), a Hann
    // window with padding, a narrower sweep.
    Scene bench;
    std::string error;
    ASSERT_TRUE(loadSceneFile(test::projectScene("materials-bench.json"), bench, error)) << error;
    RadarConfig fiveRamps, hann, narrow;
    fiveRamps.adc.samples = 480;
    hann.processing.window = WindowKind::Hann;
    hann.processing.padding = 2;
    narrow.dds.bandwidthHz = 150.0e6;
    narrow.adc.samples = 300;
    for (const RadarConfig &config : {fiveRamps, hann, narrow}) {
        for (const char *name : {"glass", "brick", "paper"}) {
            const Procedure p = materialsProcedure(bench, name, config);
            EXPECT_NEAR(p.transmittanceDb, bench.materials.at(name).transmittanceDb, 0.5) << name;
            EXPECT_NEAR(p.reflectivityDb, bench.materials.at(name).reflectivityDb, 0.5) << name;
        }
    }
}

TEST(Acceptance, BrickWallFadesAtFortyDegrees)
{
    const RadarConfig config;
    SignalChain chain(config);
    Scene s = test::emptyScene();
    s.walls.push_back({{3.0, -10.0}, {3.0, 10.0}, "brick", {0.0, 3.0}});
    Simulator sim(s);
    std::vector<std::int16_t> codes;
    const SensorState normal = sim.initialState();
    sim.acquire(config, chain.derived(), 0.0, normal, codes);
    const auto result = chain.run(codes);
    ASSERT_FALSE(result.targets->empty());
    EXPECT_NEAR(result.targets->front().rangeM, 3.0, 0.25);
    SensorState oblique = normal;
    oblique.headingDeg = 40.0;
    const double straight = test::peakLevel(sim, config, normal, 2.5, 5.0);
    const double angled = test::peakLevel(sim, config, oblique, 2.5, 5.0);
    EXPECT_LE(angled, straight - 10.0);
}

namespace {

// Power-weighted mean and spread (standard deviation) of range over the bins between two ranges.
std::pair<double, double> rangeSpread(Simulator &sim, const RadarConfig &config, const SensorState &state, double fromM,
                                      double toM)
{
    const DerivedParams d = derive(config);
    IfProcessor processor(config);
    std::vector<std::int16_t> codes;
    sim.acquire(config, d, 0.0, state, codes);
    const Spectrum &s = processor.process(codes);
    double w = 0, m1 = 0, m2 = 0;
    for (int k = d.binOfRange(fromM); k <= d.binOfRange(toM); ++k) {
        const double p = s.power.at(static_cast<std::size_t>(k)), r = k * s.binM;
        w += p, m1 += p * r, m2 += p * r * r;
    }
    const double mean = m1 / w;
    return {mean, std::sqrt(std::max(0.0, m2 / w - mean * mean))};
}

} // namespace

TEST(Acceptance, RoughWallSeenObliquelyIsSpreadOverTheRangesTheBeamLights)
{
    // Straight on, a brick wall 6 m away is one sharp echo at 6 m. At 45 deg the specular part
    // is gone and what remains comes from the strip the beam lights, 7.1-11.3 m away (+-13 deg
    // around the boresight's 8.5 m): a plateau metres wide, not a point at 8.5 m.
    const RadarConfig config = perRampConfig();
    Scene s = test::emptyScene();
    s.sensor.noiseFloorDb = -140;
    s.walls.push_back({{6.0, -30.0}, {6.0, 30.0}, "brick", {0.0, 3.0}});
    Simulator sim(s);
    SensorState st = sim.initialState();
    const auto [normalMean, normalSpread] = rangeSpread(sim, config, st, 3.0, 20.0);
    EXPECT_NEAR(normalMean, 6.0, 0.2);
    EXPECT_LT(normalSpread, 0.4);
    st.headingDeg = 45.0;
    const auto [obliqueMean, obliqueSpread] = rangeSpread(sim, config, st, 3.0, 20.0);
    EXPECT_GT(obliqueSpread, 0.8);
    EXPECT_GT(obliqueMean, 7.5);
    EXPECT_LT(obliqueMean, 10.5);
}

TEST(Acceptance, VisibilityProcedureGivesBackTheMaterials)
{
    // Thesis 6.2.2: the sensor 2 m from a wall, always aimed at the same spot, from -50 to 50
    // deg; the -3 dB width of the echo is the visibility, the level far out the diffuse floor.
    // A rough wall scatters from the whole strip the beam lights, spread over range and with
    // speckle: the echo's power is summed over range and averaged over spots along the wall,
    // as the thesis averaged its measurements. The spots lie 2 m apart, wider than the strip
    // the beam lights, so each sees other scatterers (independent speckle).
    RadarConfig config = perRampConfig();
    config.processing.padding = 8;
    for (const std::string material : {"brick", "glass", "aluminium"}) {
        Scene s = test::emptyScene();
        s.walls.push_back({{2.0, -60.0}, {2.0, 60.0}, material, {0.0, 3.0}});
        Simulator sim(s);
        std::vector<double> levels;
        for (int deg = -50; deg <= 50; ++deg) {
            const double a = deg * kPi / 180.0;
            double power = 0;
            constexpr int kSpots = 41;
            for (int spot = 0; spot < kSpots; ++spot) {
                SensorState st = sim.initialState();
                st.x = 2.0 - 2.0 * std::cos(a);
                st.y = 2.0 * (spot - kSpots / 2) - 2.0 * std::sin(a);
                st.headingDeg = -deg;
                power += std::pow(10.0, test::echoPower(sim, config, st, 1.0, 8.0) / 10.0) / kSpots;
            }
            levels.push_back(10.0 * std::log10(power));
        }
        const Material &m = s.materials.at(material);
        EXPECT_NEAR(halfPowerWidth(levels, -50.0, 1.0), m.visibilityDeg, 1.0) << material;
        const double normal = levels[50];
        if (m.diffuseDb > -30.0) { // lower floors are under the noise at 2 m
            EXPECT_NEAR(levels.front() - normal, m.diffuseDb, 1.0) << material;
        }
        EXPECT_LT(levels.back() - normal, -10.0) << material;
    }
}

TEST(Acceptance, ReflectorSeenThroughGlassHiddenByBrick)
{
    const RadarConfig config;
    SignalChain chain(config);
    const DerivedParams d = chain.derived();
    auto reflectorBehind = [&](const std::string &material, bool &detected) {
        Scene s = test::emptyScene();
        s.walls.push_back({{3.0, -5.0}, {3.0, 5.0}, material, {0.0, 3.0}});
        s.reflectors.push_back(test::reflectorAt(7.0, 0.0));
        Simulator sim(s);
        std::vector<std::int16_t> codes;
        sim.acquire(config, d, 0.0, sim.initialState(), codes);
        const auto result = chain.run(codes);
        detected = std::any_of(result.targets->begin(), result.targets->end(),
                               [](const Target &t) { return std::abs(t.rangeM - 7.0) < 0.3; });
        return test::meanLevelAt(sim, config, sim.initialState(), d.binOfRange(7.0), 10);
    };
    bool glassDetected = false, brickDetected = false;
    const double glass = reflectorBehind("glass", glassDetected);
    const double brick = reflectorBehind("brick", brickDetected);
    EXPECT_TRUE(glassDetected);
    EXPECT_LE(brick, glass - 5.0); // the thesis' 60 cm brick wall, -8.3 dB, against glass's -2.7 dB
    // Two brick walls in a row: the losses add.
    Scene s = test::emptyScene();
    s.walls.push_back({{3.0, -5.0}, {3.0, 5.0}, "brick", {0.0, 3.0}});
    s.walls.push_back({{3.6, -5.0}, {3.6, 5.0}, "brick", {0.0, 3.0}});
    s.reflectors.push_back(test::reflectorAt(7.0, 0.0));
    Simulator thick(s);
    EXPECT_LE(test::meanLevelAt(thick, config, thick.initialState(), d.binOfRange(7.0), 10), glass - 10.0);
}

TEST(Acceptance, TriangleMoverRadialSpeed)
{
    RadarConfig config = perRampConfig();
    config.dds.pattern = SweepPattern::Triangle;
    config.adc.samples = 576; // 6 ramps: 3 up, 3 down
    SignalChain chain(config);
    const DerivedParams d = chain.derived();
    Scene s = test::emptyScene();
    Mover m;
    m.path = {{12.0, 0.0}, {1.0, 0.0}};
    m.speedMps = 1.5;
    s.movers.push_back(m);
    Simulator sim(s);
    std::vector<std::int16_t> codes;
    int checked = 0;
    for (double t = 0.5; t < 6.0; t += 0.7) {
        sim.acquire(config, d, t, sim.initialState(), codes);
        const auto result = chain.run(codes);
        ASSERT_FALSE(result.moving.empty()) << t;
        const double trueRange = 12.0 - 1.5 * t;
        const auto best = std::min_element(result.moving.begin(), result.moving.end(), [&](const auto &a, const auto &b) {
            return std::abs(a.rangeM - trueRange) < std::abs(b.rangeM - trueRange);
        });
        EXPECT_NEAR(best->radialSpeedMps, 1.5, 0.2) << "at t = " << t;
        EXPECT_NEAR(best->rangeM, trueRange, 0.15) << "at t = " << t;
        ++checked;
    }
    EXPECT_GE(checked, 7);
}
