// The lobe readings against closed forms: a Gaussian beam (a parabola in dB) has its width at
// half power exactly where 10 log10(2) is lost; a pattern built of separate Gaussian lobes has
// its sidelobes where they were put.

#include "lobeanalysis.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace radar::characterization;

namespace {

// Power exp(-4 ln2 (a - c)^2 / w^2): half power at c +- w/2; in dB a parabola.
double gaussianDb(double a, double centre, double widthDeg, double peakDb = 0)
{
    const double u = 2.0 * (a - centre) / widthDeg;
    return peakDb - kHalfPowerDb * u * u;
}

std::vector<double> angles(double from, double to, double step)
{
    std::vector<double> v;
    for (double a = from; a <= to + 1e-9; a += step)
        v.push_back(a);
    return v;
}

} // namespace

TEST(LobeAnalysis, HalfPowerWidthOfAGaussianNodesOnTheCrossing)
{
    const auto a = angles(-40, 40, 1);
    std::vector<double> l;
    for (double x : a)
        l.push_back(gaussianDb(x, 0, 26));
    // The crossings fall on nodes (+-13): the interpolation gives them exactly.
    EXPECT_NEAR(halfPowerWidth(a, l), 26.0, 1e-9);
}

TEST(LobeAnalysis, HalfPowerWidthInterpolatesBetweenNodes)
{
    const auto a = angles(-40, 40, 1);
    std::vector<double> l;
    for (double x : a)
        l.push_back(gaussianDb(x, 0, 25));
    // By hand: between 12 and 13 deg the dB levels are -K (24/25)^2 and -K (26/25)^2; the
    // chord crosses -K at 12 + (1 - 0.9216) / (1.0816 - 0.9216) = 12.49 deg, each side.
    const double chord = 12.0 + (1.0 - 0.9216) / (1.0816 - 0.9216);
    EXPECT_NEAR(halfPowerWidth(a, l), 2.0 * chord, 1e-9);
    // The Gaussian fit has no chord error: the width itself.
    const GaussianFit fit = fitGaussianLobe(a, l);
    ASSERT_TRUE(fit.ok);
    EXPECT_NEAR(fit.widthDeg, 25.0, 1e-9);
    EXPECT_NEAR(fit.centreDeg, 0.0, 1e-9);
    EXPECT_NEAR(fit.widthStdDeg, 0.0, 1e-6);
}

TEST(LobeAnalysis, GaussianFitFindsAnOffCentreLobeAndItsPeak)
{
    const auto a = angles(-30, 30, 2);
    std::vector<double> l;
    for (double x : a)
        l.push_back(gaussianDb(x, 3.3, 14, -17.5));
    const GaussianFit fit = fitGaussianLobe(a, l);
    ASSERT_TRUE(fit.ok);
    EXPECT_NEAR(fit.centreDeg, 3.3, 1e-9);
    EXPECT_NEAR(fit.widthDeg, 14.0, 1e-9);
    EXPECT_NEAR(fit.peakDb, -17.5, 1e-9);
}

TEST(LobeAnalysis, GaussianFitWidthUncertaintyGrowsWithNoise)
{
    const auto a = angles(-20, 20, 1);
    std::vector<double> clean, noisy;
    for (std::size_t i = 0; i < a.size(); ++i) {
        clean.push_back(gaussianDb(a[i], 0, 20));
        noisy.push_back(clean.back() + (i % 2 ? 0.2 : -0.2));
    }
    const GaussianFit c = fitGaussianLobe(a, clean), n = fitGaussianLobe(a, noisy);
    ASSERT_TRUE(c.ok && n.ok);
    EXPECT_GT(n.widthStdDeg, 10.0 * c.widthStdDeg + 1e-3);
    EXPECT_NEAR(n.widthDeg, 20.0, 3.0 * n.widthStdDeg + 0.05);
}

TEST(LobeAnalysis, WidthIsNaNWhenTheScanNeverFallsToHalfPower)
{
    const auto a = angles(-5, 5, 1);
    std::vector<double> l;
    for (double x : a)
        l.push_back(gaussianDb(x, 0, 26));
    EXPECT_TRUE(std::isnan(halfPowerWidth(a, l)));
}

TEST(LobeAnalysis, SidelobesOfAKnownPattern)
{
    // Main lobe 8 deg wide at 0; first sidelobes at +-16 deg, -1 dB; second at +-27 deg,
    // -4.5 dB; each lobe a Gaussian 5 deg wide, summed in power on a -40 dB floor with a
    // 0.5 dB ripple that must not count.
    const auto a = angles(-40, 40, 1);
    std::vector<double> l;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const double x = a[i];
        double p = std::pow(10.0, gaussianDb(x, 0, 8) / 10.0);
        for (double s : {-1.0, 1.0}) {
            p += std::pow(10.0, gaussianDb(x, 16 * s, 5, -1.0) / 10.0);
            p += std::pow(10.0, gaussianDb(x, 27 * s, 5, -4.5) / 10.0);
        }
        p += std::pow(10.0, (-40.0 + (i % 2 ? 0.5 : 0.0)) / 10.0);
        l.push_back(10.0 * std::log10(p));
    }
    const CrossSection c = analyseCrossSection(a, l);
    ASSERT_EQ(c.sidelobes.size(), 4u);
    EXPECT_NEAR(std::abs(c.sidelobes[0].angleDeg), 16.0, 1e-9);
    EXPECT_NEAR(std::abs(c.sidelobes[1].angleDeg), 16.0, 1e-9);
    EXPECT_NEAR(c.sidelobes[0].levelDb, -1.0, 0.01);
    EXPECT_NEAR(c.sidelobes[1].levelDb, -1.0, 0.01);
    EXPECT_NEAR(std::abs(c.sidelobes[2].angleDeg), 27.0, 1e-9);
    EXPECT_NEAR(c.sidelobes[3].levelDb, -4.5, 0.01);
    EXPECT_NEAR(c.widthDeg, 8.0, 0.05);
    EXPECT_DOUBLE_EQ(c.peakDeg, 0.0);
}

TEST(LobeAnalysis, SingleLobeHasNoSidelobesAndLevelsRelativeToMaximum)
{
    const auto a = angles(-40, 40, 1);
    std::vector<double> l;
    for (double x : a)
        l.push_back(std::max(gaussianDb(x, 0, 26, -22.0), -40.0));
    const CrossSection c = analyseCrossSection(a, l);
    EXPECT_TRUE(c.sidelobes.empty());
    EXPECT_DOUBLE_EQ(c.levelsDb[40], 0.0);
    EXPECT_NEAR(c.levelsDb[0], -40.0 + 22.0, 1e-9);
}
