// Sub-bin refinement: exact on noiseless tones at any offset, window and padding; within 2x the
// Cramer-Rao bound on noisy tones at 20 dB SNR.
#include "detector.h"
#include "synthetictone.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace radar;
using radar::test::makeCapture;

namespace {

RadarConfig maxConfig(WindowKind w, int padding, RampProcessing ramps = RampProcessing::WholeCapture)
{
    RadarConfig c;
    c.processing.window = w;
    c.processing.padding = padding;
    c.processing.ramps = ramps;
    c.detector.mode = DetectorMode::Max;
    return c;
}

} // namespace

TEST(SubBinRefiner, NoiselessTonesAreLocatedAndLevelledExactly)
{
    for (WindowKind w : {WindowKind::Rectangular, WindowKind::Hann, WindowKind::Hamming, WindowKind::Blackman}) {
        for (int pad : {1, 2, 8}) {
            const RadarConfig c = maxConfig(w, pad);
            IfProcessor p(c);
            Detector det(p);
            std::mt19937 rng(5);
            for (double bin : {30.0, 41.27, 55.5, 72.81, 99.93}) {
                const double f = bin * p.derived().binHz * pad;
                const auto &targets = det.detect(p.process(makeCapture(288, p.derived().sampleRateHz, {{f, 1000, 1.1}}, 0, rng)));
                ASSERT_EQ(targets.size(), 1u);
                // Quantisation to integer codes and the real signal's mirror image leave ~1e-3 bins.
                EXPECT_NEAR(targets[0].bin / pad, bin, 0.01) << toString(w) << " pad " << pad;
                EXPECT_NEAR(targets[0].rangeM, bin * pad * p.derived().binM, 0.01 * p.derived().binM * pad);
                EXPECT_NEAR(targets[0].levelDb, 20 * std::log10(1000.0 / 2048.0), 0.1) << toString(w) << " pad " << pad;
            }
        }
    }
}

TEST(SubBinRefiner, PowerSpectraOfRampsAreRefinedToo)
{
    const RadarConfig c = maxConfig(WindowKind::Hann, 2, RampProcessing::PerRamp);
    IfProcessor p(c);
    Detector det(p);
    std::mt19937 rng(5);
    for (double bin : {40.3, 60.7}) {
        const double f = bin * p.derived().binHz * 2;
        const auto &targets = det.detect(p.process(makeCapture(288, p.derived().sampleRateHz, {{f, 1000, 0}}, 0, rng)));
        ASSERT_EQ(targets.size(), 1u);
        EXPECT_NEAR(targets[0].bin / 2, bin, 0.03);
    }
}

TEST(SubBinRefiner, RmsErrorAtTwentyDbSnrIsWithinTwiceTheCramerRaoBound)
{
    for (WindowKind w : {WindowKind::Rectangular, WindowKind::Hann}) {
        const RadarConfig c = maxConfig(w, 1);
        IfProcessor p(c);
        Detector det(p);
        std::mt19937 rng(11);
        std::uniform_real_distribution<double> binDist(35.0, 110.0), phaseDist(0.0, 2 * std::numbers::pi);
        const double amplitude = 800.0;
        const double snr = 100.0; // 20 dB
        const double sigma = amplitude / std::sqrt(2 * snr);
        double sumSq = 0;
        const int trials = 1500;
        for (int i = 0; i < trials; ++i) {
            const double bin = binDist(rng);
            const auto codes = makeCapture(288, p.derived().sampleRateHz,
                                           {{bin * p.derived().binHz, amplitude, phaseDist(rng)}}, sigma, rng);
            const auto &targets = det.detect(p.process(codes));
            ASSERT_EQ(targets.size(), 1u);
            sumSq += (targets[0].bin - bin) * (targets[0].bin - bin);
        }
        const double rms = std::sqrt(sumSq / trials);
        const double crb = radar::test::frequencyCrbBins(288, snr);
        // The bound is for the unwindowed data; a taper discards part of the information at
        // the segment ends and raises the windowed data's own bound, so Hann gets 2.5x.
        const double allowed = w == WindowKind::Rectangular ? 2.0 : 2.5;
        EXPECT_LT(rms, allowed * crb) << toString(w) << ": rms " << rms << " bins, CRB " << crb;
        EXPECT_GT(rms, 0.8 * crb) << "an estimator cannot beat the bound: the test is broken";
    }
}
