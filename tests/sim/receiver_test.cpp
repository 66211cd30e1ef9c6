// The receive chain against closed forms: band-pass edges, the AGC's gain law, decimation as
// the mean of raw samples, and linearity (the AGC never follows the signal).

#include "beampattern.h"
#include "geometry.h"
#include "physics.h"
#include "receiver.h"
#include "simtestsupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

using namespace radar;
using namespace radar::sim;

namespace {

double db(std::complex<double> h)
{
    return 20.0 * std::log10(std::abs(h));
}

} // namespace

TEST(Receiver, BandPassIsMinusThreeDbAtTheEdgesAndRollsOff)
{
    const Receiver r(8);
    EXPECT_NEAR(db(r.bandPass(kIfLowEdgeHz)), -3.01, 0.05);
    EXPECT_NEAR(db(r.bandPass(kIfHighEdgeHz)), -3.01, 0.05);
    EXPECT_NEAR(db(r.bandPass(5660.0)), 0.0, 0.05);               // geometric centre
    EXPECT_NEAR(db(r.bandPass(kIfLowEdgeHz / 2.0)), -12.3, 0.1);  // 2nd order: 40 dB/decade
    EXPECT_NEAR(db(r.bandPass(2.0 * kIfHighEdgeHz)), -12.3, 0.1);
    // A real filter has phase: +90 deg at the high-pass corner.
    EXPECT_NEAR(std::arg(r.bandPass(kIfLowEdgeHz)), kPi / 2.0, 0.05);
    // Real impulse response: H(-f) = conj(H(f)).
    EXPECT_NEAR(std::abs(r.bandPass(-3000.0) - std::conj(r.bandPass(3000.0))), 0.0, 1e-12);
}

TEST(Receiver, AgcGainSlopeLimitedToFortyDb)
{
    const Receiver r(8);
    EXPECT_DOUBLE_EQ(r.agcGain(500.0), 1.0);
    EXPECT_DOUBLE_EQ(r.agcGain(1000.0), 1.0);
    EXPECT_NEAR(20.0 * std::log10(r.agcGain(3162.28)), 20.0, 1e-3); // 40 dB per decade
    EXPECT_NEAR(20.0 * std::log10(r.agcGain(10000.0)), kAgcRangeDb, 1e-9);
    EXPECT_NEAR(20.0 * std::log10(r.agcGain(30000.0)), kAgcRangeDb, 1e-9);
}

TEST(Receiver, DecimationIsTheMeanOfRawSamples)
{
    for (int divider : {1, 3, 8, 50}) {
        const Receiver r(divider);
        for (double f : {700.0, 9000.0, -25000.0}) {
            std::complex<double> mean = 0;
            for (int j = 0; j < divider; ++j)
                mean += std::polar(1.0, 2.0 * kPi * f * j / kAdcRateHz);
            mean /= static_cast<double>(divider);
            EXPECT_NEAR(std::abs(r.decimation(f) - mean), 0.0, 1e-12) << divider << " " << f;
        }
    }
}

TEST(Receiver, LevelsAreLinearInTheEcho)
{
    // A 10 dB stronger reflector reads 10 dB more: the gain control never follows the signal.
    const RadarConfig config;
    const DerivedParams d = derive(config);
    double level[2];
    for (int i = 0; i < 2; ++i) {
        Scene s = test::emptyScene();
        s.reflectors.push_back(test::reflectorAt(6.0, 0.0, 1.3, i == 0 ? 0.0 : 10.0));
        Simulator sim(s);
        level[i] = test::meanLevelAt(sim, config, sim.initialState(), d.binOfRange(6.0), 10);
    }
    EXPECT_NEAR(level[1] - level[0], 10.0, 0.2);
}

TEST(BeamPattern, LambdaLobesAndNulls)
{
    SensorSpec spec;
    const BeamPattern beam(spec);
    auto el = [&](double deg) { return 10.0 * std::log10(beam.elevationGain(deg * kPi / 180.0)); };
    EXPECT_NEAR(el(0.0), 0.0, 1e-9);
    EXPECT_NEAR(el(14.5), -1.0, 1e-9);
    EXPECT_NEAR(el(-14.5), -1.0, 1e-9);
    EXPECT_NEAR(el(25.5), -4.5, 1e-9);
    EXPECT_NEAR(el(-25.5), -4.5, 1e-9);
    EXPECT_LE(el(9.0), -29.9);
    EXPECT_LE(el(-20.0), -29.9);
    EXPECT_LE(el(35.0), -29.9);
    EXPECT_NEAR(el(4.5), -3.01, 0.01); // main lobe two-way half-power width 9 deg
    auto az = [&](double deg) { return 10.0 * std::log10(beam.azimuthGain(deg * kPi / 180.0)); };
    EXPECT_NEAR(az(13.0), -3.0103, 1e-6);
    EXPECT_NEAR(az(-13.0), -3.0103, 1e-6);
    EXPECT_EQ(beam.azimuthGain(100.0 * kPi / 180.0), 0.0);
}
