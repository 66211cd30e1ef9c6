// The visibility readings on known reflection characteristics: a specular lobe (Gaussian in
// power) over a diffuse floor, clean and with speckle.

#include "visibilityanalysis.h"

#include "lobeanalysis.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace radar::characterization;

namespace {

// Power A exp(-4 ln2 (a/w)^2) + F with A = 1, as dB.
double lobeOverFloorDb(double a, double w, double floor)
{
    return 10.0 * std::log10(std::exp(-4.0 * std::log(2.0) * (a / w) * (a / w)) + floor);
}

} // namespace

TEST(VisibilityAnalysis, WidthOfALobeOverAFloor)
{
    std::vector<double> a, l;
    for (int deg = -50; deg <= 50; ++deg) {
        a.push_back(deg);
        l.push_back(lobeOverFloorDb(deg, 26.0, 0.1) - 7.0); // any reference
    }
    VisibilityReport r;
    analyseVisibilityLevels(a, l, r);
    // Half of the top (1.1) where g = (1 - 0.1) / 2: h = (w/2) sqrt(ln(1/0.45) / ln 2).
    const double want = 26.0 * std::sqrt(std::log(1.0 / 0.45) / std::log(2.0));
    EXPECT_NEAR(r.visibilityDeg, want, 0.06); // the fine grid's step is 0.05 deg
    EXPECT_NEAR(r.rawVisibilityDeg, want, 0.02);
    EXPECT_NEAR(r.centreDeg, 0.0, 0.05);
    ASSERT_EQ(r.angles.size(), 101u);
    EXPECT_DOUBLE_EQ(r.angles[50].levelDb, 0.0);
}

TEST(VisibilityAnalysis, DiffuseFloorBeyondTwiceTheHalfPowerAngle)
{
    // A lobe 10 deg wide on a floor 10 dB under it, sampled every 5 deg: beyond +-10 deg the
    // lobe adds at most 0.002 of the floor's 0.1, so the floor reads 10 log10(0.1 / 1.1).
    std::vector<double> a, l;
    for (int deg = -50; deg <= 50; deg += 5) {
        a.push_back(deg);
        l.push_back(lobeOverFloorDb(deg, 10.0, 0.1));
    }
    VisibilityReport r;
    analyseVisibilityLevels(a, l, r);
    EXPECT_NEAR(r.diffuseDb, 10.0 * std::log10(0.1 / 1.1), 0.02);
}

TEST(VisibilityAnalysis, SpeckleLeavesTheFittedWidthNearTheLobe)
{
    // +-3 dB at alternate angles (a rough surface's speckle): the raw crossing lands next to the
    // peak, the fit stays within a degree of the clean width.
    std::vector<double> a, l;
    const double clean = 26.0 * std::sqrt(std::log(1.0 / 0.49) / std::log(2.0));
    for (int deg = -50; deg <= 50; ++deg) {
        a.push_back(deg);
        const double speckle = (deg * 7 % 3 == 0) ? 2.5 : (deg % 2 ? -3.0 : 1.0);
        l.push_back(lobeOverFloorDb(deg, 26.0, 0.02) + speckle);
    }
    VisibilityReport r;
    analyseVisibilityLevels(a, l, r);
    EXPECT_NEAR(r.visibilityDeg, clean, 1.0);
    EXPECT_GT(std::abs(r.rawVisibilityDeg - clean), 5.0);
}

TEST(VisibilityAnalysis, FloorUndefinedWhenNothingLiesBeyondTwiceTheHalfAngle)
{
    std::vector<double> a, l;
    for (int deg = -20; deg <= 20; ++deg) {
        const double u = 2.0 * deg / 26.0;
        a.push_back(deg);
        l.push_back(-kHalfPowerDb * u * u);
    }
    VisibilityReport r;
    analyseVisibilityLevels(a, l, r);
    EXPECT_NEAR(r.visibilityDeg, 26.0, 0.06);
    EXPECT_TRUE(std::isnan(r.diffuseDb));
}
