// The vectorisable dB conversion against libm over the whole range the spectra use.
#include "fastmath.h"

#include <gtest/gtest.h>

#include <cmath>

TEST(FastMath, PowerToDbMatchesLog10)
{
    double worst = 0;
    for (double exponent = -29.0; exponent <= 6.0; exponent += 0.001) {
        const float power = static_cast<float>(std::pow(10.0, exponent));
        const double exact = 10.0 * std::log10(static_cast<double>(power));
        worst = std::max(worst, std::abs(radar::fastPowerToDb(power) - exact));
    }
    EXPECT_LT(worst, 1e-4); // dB
}

TEST(FastMath, SilenceIsFiniteAndVeryLow)
{
    EXPECT_NEAR(radar::fastPowerToDb(0.0f), -370.0, 0.01);
}
