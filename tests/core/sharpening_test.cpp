// Thesis eq. 5.1: subtract the local mean, the window clipped at the borders.
#include "sharpening.h"

#include <gtest/gtest.h>

using namespace radar;

TEST(Sharpening, SubtractsTheLocalMeanByHand)
{
    const std::vector<float> a = {1, 2, 9, 2, 1};
    const auto s = sharpen(a, 2); // windows of i-1..i+1
    EXPECT_FLOAT_EQ(s[0], 1 - (1 + 2) / 2.0f);
    EXPECT_FLOAT_EQ(s[1], 2 - (1 + 2 + 9) / 3.0f);
    EXPECT_FLOAT_EQ(s[2], 9 - (2 + 9 + 2) / 3.0f);
    EXPECT_FLOAT_EQ(s[4], 1 - (2 + 1) / 2.0f);
}

TEST(Sharpening, FlatInputBecomesZeroAndPeaksStayPositive)
{
    std::vector<float> a(20, -60.0f);
    a[10] = -20.0f;
    const auto s = sharpen(a, 4);
    EXPECT_FLOAT_EQ(s[0], 0.0f);
    EXPECT_GT(s[10], 30.0f);
    EXPECT_LT(s[9], 0.0f);
}

TEST(Sharpening, WidthZeroLeavesNothing)
{
    const std::vector<float> a = {3, 4};
    const auto s = sharpen(a, 0);
    EXPECT_FLOAT_EQ(s[0], 0.0f);
    EXPECT_FLOAT_EQ(s[1], 0.0f);
}
