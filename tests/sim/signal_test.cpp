// The IF signal against closed forms: beat frequency, Doppler, lambda/2 interference, noise
// floor, 12-bit codes, determinism.

#include "geometry.h"
#include "ifsynthesizer.h"
#include "noisesource.h"
#include "physics.h"
#include "simtestsupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>

using namespace radar;
using namespace radar::sim;

namespace {

// Frequency of the strongest tone in samples [first, first+count), searched in 0.5 Hz steps
// around `guessHz` (rectangular window, no padding limits).
double toneFrequency(const std::vector<std::int16_t> &codes, int first, int count, double fs, double guessHz)
{
    double mean = 0;
    for (int n = 0; n < count; ++n)
        mean += codes[static_cast<std::size_t>(first + n)];
    mean /= count;
    double best = guessHz, bestPower = -1;
    for (double f = guessHz - 600.0; f <= guessHz + 600.0; f += 0.5) {
        std::complex<double> s = 0;
        for (int n = 0; n < count; ++n)
            s += (codes[static_cast<std::size_t>(first + n)] - mean) * std::polar(1.0, -2.0 * kPi * f * n / fs);
        if (std::norm(s) > bestPower) {
            bestPower = std::norm(s);
            best = f;
        }
    }
    return best;
}

Scene quietScene()
{
    Scene s = test::emptyScene();
    s.sensor.noiseFloorDb = -150.0;
    return s;
}

} // namespace

TEST(Signal, BeatFrequencyIsTwoBRoverCT)
{
    RadarConfig config;
    config.adc.samples = 1152; // 12 ramps; the first (after its transition) is analysed
    const DerivedParams d = derive(config);
    for (double range : {2.0, 5.5, 11.3}) {
        Scene s = quietScene();
        s.reflectors.push_back(test::reflectorAt(range, 0.0));
        Simulator sim(s);
        std::vector<std::int16_t> codes;
        sim.acquire(config, d, 0.0, sim.initialState(), codes);
        const double expected = 2.0 * d.bandwidthHz * range / (kSpeedOfLight * d.sweepS);
        const int first = d.transitionSamples, count = static_cast<int>(std::floor(d.samplesPerRamp)) - d.transitionSamples;
        EXPECT_NEAR(toneFrequency(codes, first, count, d.sampleRateHz, expected), expected, 15.0) << range;
    }
}

TEST(Signal, TriangleDopplerShiftsUpAndDownSweepsOppositely)
{
    RadarConfig config;
    config.dds.pattern = SweepPattern::Triangle;
    const DerivedParams d = derive(config);
    Scene s = quietScene();
    Mover m;
    m.path = {{8.0, 0.0}, {0.0, 0.0}};
    m.speedMps = 1.5;
    s.movers.push_back(m);
    Simulator sim(s);
    std::vector<std::int16_t> codes;
    const double t = 1.0; // mover at 6.5 m, approaching
    sim.acquire(config, d, t, sim.initialState(), codes);
    const double range = 6.5;
    const double fb = 2.0 * d.bandwidthHz * range / (kSpeedOfLight * d.sweepS);
    const double fD = 2.0 * 1.5 * d.carrierHz / kSpeedOfLight;
    const int count = static_cast<int>(std::floor(d.samplesPerRamp)) - d.transitionSamples;
    const int upStart = d.transitionSamples;
    const int downStart = static_cast<int>(std::lround(d.samplesPerRamp)) + d.transitionSamples;
    const double up = toneFrequency(codes, upStart, count, d.sampleRateHz, fb - fD);
    const double down = toneFrequency(codes, downStart, count, d.sampleRateHz, fb + fD);
    EXPECT_NEAR((down - up) / 2.0, fD, 15.0);
    EXPECT_NEAR((down + up) / 2.0, fb, 30.0); // the mover also moves 2 mm between ramps
}

TEST(Signal, TwoScatterersInterfereWithHalfWavelengthPeriod)
{
    // Thesis 6.3.1: a millimetric shift changes the response with a lambda/2 period.
    const RadarConfig config;
    const DerivedParams d = derive(config);
    const int bin = d.binOfRange(4.0);
    std::vector<double> level;
    const double stepM = 0.0002;
    for (int i = 0; i <= 80; ++i) {
        Scene s = quietScene();
        s.reflectors.push_back(test::reflectorAt(4.0, 0.0));
        s.reflectors.push_back(test::reflectorAt(4.0 + i * stepM, 0.0));
        Simulator sim(s);
        level.push_back(test::meanLevelAt(sim, config, sim.initialState(), bin, 1));
    }
    // Minima: local minima well below the maxima.
    std::vector<int> minima;
    for (int i = 1; i + 1 < static_cast<int>(level.size()); ++i)
        if (level[i] < level[i - 1] && level[i] <= level[i + 1])
            minima.push_back(i);
    ASSERT_GE(minima.size(), 2u);
    const double period = (minima.back() - minima.front()) * stepM / static_cast<double>(minima.size() - 1);
    EXPECT_NEAR(period, d.wavelengthM / 2.0, 0.03 * d.wavelengthM / 2.0);
    const double maxLevel = *std::max_element(level.begin(), level.end());
    EXPECT_LT(level[static_cast<std::size_t>(minima.front())], maxLevel - 15.0);
    EXPECT_NEAR(maxLevel - level.front(), 0.0, 0.5); // in phase at zero separation: the maximum
}

TEST(Signal, NoiseFloorIsTheScenesLevel)
{
    // The thesis configuration as scene.md defines the floor: rectangular window, whole capture
    // (a per-ramp segment is a third as long, so its bins hold 4.8 dB more noise in dBFS).
    const RadarConfig config = thesisWholeCaptureConfig();
    const DerivedParams d = derive(config);
    for (double floorDb : {-75.0, -60.0}) {
        Scene s = test::emptyScene();
        s.sensor.noiseFloorDb = floorDb;
        Simulator sim(s);
        IfProcessor processor(config);
        std::vector<std::int16_t> codes;
        double sum = 0;
        int n = 0;
        for (int a = 0; a < 40; ++a) {
            sim.acquire(config, d, 0.0, sim.initialState(), codes);
            const Spectrum &sp = processor.process(codes);
            for (int k = sp.firstBandBin; k <= sp.lastBandBin; ++k, ++n)
                sum += sp.power[static_cast<std::size_t>(k)];
        }
        EXPECT_NEAR(10.0 * std::log10(sum / n), floorDb, 0.7);
    }
}

TEST(Signal, CodesAreTwelveBitAndClipped)
{
    RadarConfig config;
    config.adc.samples = 500;
    config.adc.divider = 3;
    const DerivedParams d = derive(config);
    Scene s = test::emptyScene();
    s.reflectors.push_back(test::reflectorAt(1.2, 0.0, 1.3, 60.0)); // far above full scale
    Simulator sim(s);
    std::vector<std::int16_t> codes;
    sim.acquire(config, d, 0.0, sim.initialState(), codes);
    ASSERT_EQ(codes.size(), 500u);
    const auto [lo, hi] = std::minmax_element(codes.begin(), codes.end());
    EXPECT_EQ(*lo, -2048);
    EXPECT_EQ(*hi, 2047);
}

TEST(Signal, SameSeedSameSamplesOtherSeedOtherNoise)
{
    Scene s;
    std::string error;
    ASSERT_TRUE(loadSceneFile(test::projectScene("entrance-hall.json"), s, error)) << error;
    const RadarConfig config;
    const DerivedParams d = derive(config);
    Simulator a(s), b(s);
    std::vector<std::int16_t> ca, cb, first;
    for (int i = 0; i < 3; ++i) {
        const SensorState st = a.trajectoryState(0.5 * i, a.initialState());
        a.acquire(config, d, 0.5 * i, st, ca);
        b.acquire(config, d, 0.5 * i, st, cb);
        EXPECT_EQ(ca, cb);
        if (i == 0)
            first = ca;
    }
    b.setSeed(s.seed); // restarts the sequence
    b.acquire(config, d, 0.0, b.trajectoryState(0.0, b.initialState()), cb);
    EXPECT_EQ(cb, first);
    b.setSeed(s.seed + 1);
    b.acquire(config, d, 0.0, b.trajectoryState(0.0, b.initialState()), cb);
    EXPECT_NE(cb, first);
    // Consecutive acquisitions of a static state differ by noise only.
    a.setSeed(1);
    a.acquire(config, d, 0.0, a.initialState(), ca);
    a.acquire(config, d, 0.0, a.initialState(), cb);
    EXPECT_NE(ca, cb);
}

TEST(Signal, TransitionFadesInAtEachRampStart)
{
    RadarConfig config;
    config.adc.divider = 1; // 13 transition samples at 590 ksps
    config.adc.samples = 2400;
    const DerivedParams d = derive(config);
    ASSERT_GT(d.transitionSamples, 5);
    Scene s = quietScene();
    s.reflectors.push_back(test::reflectorAt(6.0, 0.0));
    Simulator sim(s);
    std::vector<std::int16_t> codes;
    sim.acquire(config, d, 0.0, sim.initialState(), codes);
    const int rampStart = static_cast<int>(std::ceil(d.samplesPerRamp)); // second ramp
    double transition = 0, valid = 0;
    for (int i = 0; i < d.transitionSamples / 2; ++i)
        transition = std::max(transition, std::abs(static_cast<double>(codes[static_cast<std::size_t>(rampStart + i)])));
    for (int i = d.transitionSamples; i < static_cast<int>(d.samplesPerRamp) - 2; ++i)
        valid = std::max(valid, std::abs(static_cast<double>(codes[static_cast<std::size_t>(rampStart + i)])));
    EXPECT_LT(transition, 0.5 * valid);
}

TEST(Signal, BrokenConfigurationGivesSilenceNotACrash)
{
    RadarConfig config;
    config.dds.nincr = 0; // fails validation: sweep of zero length
    config.adc.samples = 64;
    const DerivedParams d = derive(config);
    Scene s = test::emptyScene();
    s.reflectors.push_back(test::reflectorAt(3.0, 0.0));
    Simulator sim(s);
    std::vector<std::int16_t> codes;
    sim.acquire(config, d, 0.0, sim.initialState(), codes);
    EXPECT_EQ(codes.size(), 64u);
}

TEST(NoiseSource, GaussianMomentsAndTails)
{
    NoiseSource noise(12345);
    const int n = 400000;
    double sum = 0, sumSq = 0, sum4 = 0;
    int beyond2 = 0, beyond3 = 0, beyondTail = 0;
    for (int i = 0; i < n; ++i) {
        const double x = noise.gaussian();
        sum += x;
        sumSq += x * x;
        sum4 += x * x * x * x;
        beyond2 += std::abs(x) > 2.0;
        beyond3 += std::abs(x) > 3.0;
        beyondTail += std::abs(x) > 3.5; // the ziggurat's base strip / tail
    }
    EXPECT_NEAR(sum / n, 0.0, 0.01);
    EXPECT_NEAR(sumSq / n, 1.0, 0.01);
    EXPECT_NEAR(sum4 / n, 3.0, 0.1);                      // Gaussian kurtosis
    EXPECT_NEAR(beyond2 / double(n), 0.0455, 0.002);
    EXPECT_NEAR(beyond3 / double(n), 0.0027, 0.0004);
    EXPECT_NEAR(beyondTail / double(n), 0.000465, 0.00015);
    NoiseSource a(7), b(7);
    for (int i = 0; i < 100; ++i)
        EXPECT_EQ(a.gaussian(), b.gaussian());
}

TEST(Signal, NonFiniteSensorStateGivesNoiseOnly)
{
    const RadarConfig config;
    const DerivedParams d = derive(config);
    Scene s = test::emptyScene();
    s.reflectors.push_back(test::reflectorAt(3.0, 0.0));
    Simulator sim(s);
    SensorState st = sim.initialState();
    st.panDeg = std::nan("");
    std::vector<std::int16_t> codes;
    sim.acquire(config, d, 0.0, st, codes);
    ASSERT_EQ(codes.size(), 288u);
    EXPECT_LT(*std::max_element(codes.begin(), codes.end()), 40); // noise of a few codes only
    EXPECT_TRUE(sim.visibleEchoes(config, d, 0.0, st).empty());
}
