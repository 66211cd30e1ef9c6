// Triangle pairing (thesis 3.4.3) against the closed form: R = mean, v from half the difference.
#include "trianglepairing.h"

#include <gtest/gtest.h>

using namespace radar;

TEST(TrianglePairing, ShiftPerSpeedIsTwelveCentimetresPerMetrePerSecond)
{
    // Thesis 4.3.4: "about 12 cm per m/s" for the default configuration.
    EXPECT_NEAR(rangeShiftPerSpeed(derive(RadarConfig{})), 0.126, 0.003);
}

TEST(TrianglePairing, PairsEachUpWithItsDownDetection)
{
    const DerivedParams d = derive(RadarConfig{});
    const double k = rangeShiftPerSpeed(d);
    // Target A at 4 m approaching at 2 m/s; target B at 9 m receding at 1 m/s.
    const std::vector<Target> up = {{0, 4.0 - 2 * k, -10, 0}, {0, 9.0 + 1 * k, -20, 0}};
    const std::vector<Target> down = {{0, 9.0 - 1 * k, -21, 0}, {0, 4.0 + 2 * k, -11, 0}};
    const auto moving = pairTriangle(up, down, d);
    ASSERT_EQ(moving.size(), 2u);
    EXPECT_NEAR(moving[0].rangeM, 4.0, 1e-9);
    EXPECT_NEAR(moving[0].radialSpeedMps, 2.0, 1e-9);
    EXPECT_NEAR(moving[1].rangeM, 9.0, 1e-9);
    EXPECT_NEAR(moving[1].radialSpeedMps, -1.0, 1e-9);
}

TEST(TrianglePairing, RejectsImplausibleSpeedsAndLevels)
{
    const DerivedParams d = derive(RadarConfig{});
    const std::vector<Target> up = {{0, 4.0, -10, 0}};
    EXPECT_TRUE(pairTriangle(up, {{0, 14.0, -10, 0}}, d).empty()); // ~40 m/s
    EXPECT_TRUE(pairTriangle(up, {{0, 4.1, -40, 0}}, d).empty());  // 30 dB apart
}
