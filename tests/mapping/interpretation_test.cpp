// Measurement interpretation (thesis 5.4) and the range weight of eq. 5.5 against values
// computed by hand.

#include "profileinterpreter.h"
#include "sharpening.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace radar::mapping;

TEST(BinTerms, Equations52And53ByHand)
{
    const MappingParams p;
    // Above T, nothing in front (n = 0, N = 1): 1/2 + 0.3 and 1/2 - 0.15.
    EXPECT_DOUBLE_EQ(binTerms(p, true, 0, 1).pMO, 0.8);
    EXPECT_DOUBLE_EQ(binTerms(p, true, 0, 1).pMF, 0.35);
    // Below T in front of everything: 1/2 - 0.1 and 1/2 + 0.05.
    EXPECT_DOUBLE_EQ(binTerms(p, false, 0, 2).pMO, 0.4);
    EXPECT_DOUBLE_EQ(binTerms(p, false, 0, 2).pMF, 0.55);
    // One of two targets in front: (N - n) / N = 1/2.
    EXPECT_DOUBLE_EQ(binTerms(p, true, 1, 2).pMO, 0.65);
    EXPECT_DOUBLE_EQ(binTerms(p, true, 1, 2).pMF, 0.425);
    EXPECT_DOUBLE_EQ(binTerms(p, false, 1, 2).pMO, 0.45);
    EXPECT_DOUBLE_EQ(binTerms(p, false, 1, 2).pMF, 0.525);
    // Two of three: 1/3.
    EXPECT_NEAR(binTerms(p, false, 2, 3).pMO, 0.5 - 0.1 / 3, 1e-15);
    // Behind the last target, n = N: no information.
    EXPECT_DOUBLE_EQ(binTerms(p, false, 3, 3).pMO, 0.5);
    EXPECT_DOUBLE_EQ(binTerms(p, false, 3, 3).pMF, 0.5);
}

TEST(RangeWeight, Equation55ByHand)
{
    MappingParams p;
    p.rangeMaxM = 25.0;
    p.rangeFalloff = 3.0;
    EXPECT_DOUBLE_EQ(rangeWeight(p, 0.0), 1.0);
    EXPECT_NEAR(rangeWeight(p, 25.0), 1.0 / 3.0, 1e-15);
    EXPECT_NEAR(rangeWeight(p, 12.5), 0.5 * 2.0 / 3.0 + 1.0 / 3.0, 1e-15);
    EXPECT_NEAR(rangeWeight(p, 5.0), 0.8 * 2.0 / 3.0 + 1.0 / 3.0, 1e-15);
    p.useRangeWeight = false;
    EXPECT_DOUBLE_EQ(rangeWeight(p, 20.0), 1.0);
}

namespace {

// 40 bins at 0.2 m, floor -60 dB, single-bin echoes at bins 10 and 20.
std::vector<float> twoTargets()
{
    std::vector<float> db(40, -60.0f);
    db[10] = -30.0f;
    db[20] = -35.0f;
    return db;
}

MappingParams testParams()
{
    MappingParams p;
    p.rangeMinM = 0.0;
    p.rangeMaxM = 7.8;
    p.interpolationStepM = 0.1; // two entries per bin
    return p;
}

} // namespace

TEST(ProfileInterpreter, SharpensWithCoresEquation51)
{
    ProfileInterpreter in(testParams());
    const auto db = twoTargets();
    in.interpret(db, 0.2);
    const std::vector<float> expected = radar::sharpen(db, 9);
    ASSERT_EQ(in.sharpened().size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i)
        EXPECT_FLOAT_EQ(in.sharpened()[i], expected[i]);
    // By hand at bin 10: mean of bins 6..14 = (-30 - 8 * 60) / 9.
    EXPECT_NEAR(in.sharpened()[10], -30.0 - (-30.0 - 480.0) / 9.0, 1e-4);
}

TEST(ProfileInterpreter, CountsTargetsInFrontOfEachBin)
{
    ProfileInterpreter in(testParams());
    in.interpret(twoTargets(), 0.2);
    EXPECT_EQ(in.targetCount(), 2);
    EXPECT_EQ(in.targetsBefore()[5], 0);
    EXPECT_EQ(in.targetsBefore()[10], 0);  // the target's own bin: nothing in front
    EXPECT_EQ(in.targetsBefore()[11], 1);
    EXPECT_EQ(in.targetsBefore()[20], 1);
    EXPECT_EQ(in.targetsBefore()[21], 2);
    EXPECT_DOUBLE_EQ(in.binTermsTable()[10].pMO, 0.8);
    EXPECT_DOUBLE_EQ(in.binTermsTable()[15].pMO, 0.45);
    EXPECT_DOUBLE_EQ(in.binTermsTable()[20].pMO, 0.65);
    EXPECT_DOUBLE_EQ(in.binTermsTable()[25].pMO, 0.5);
}

TEST(ProfileInterpreter, InterpolatesLinearlyAndStopsBehindTheLastTarget)
{
    ProfileInterpreter in(testParams());
    in.interpret(twoTargets(), 0.2);
    // The table ends at bin 21, the first bin with n = N.
    EXPECT_NEAR(in.rEnd(), 21 * 0.2, 1e-12);
    EXPECT_EQ(in.entries(), 43);
    // Entry k at range k * 0.1 m: even k on a bin, odd k half-way.
    EXPECT_NEAR(in.pMO()[20], 0.8, 1e-6);                     // bin 10
    EXPECT_NEAR(in.pMO()[21], (0.8 + 0.45) / 2, 1e-6);       // between bins 10 and 11
    EXPECT_NEAR(in.pMF()[21], (0.35 + 0.525) / 2, 1e-6);
    EXPECT_NEAR(in.pMO()[41], (0.65 + 0.5) / 2, 1e-6);       // between bins 20 and 21
    EXPECT_NEAR(in.pMO()[42], 0.5, 1e-6);                    // bin 21: no information
    EXPECT_NEAR(in.amplitude()[21], (in.sharpened()[10] + in.sharpened()[11]) / 2, 1e-5);
    EXPECT_NEAR(in.logOdds()[20], std::log(0.8 / 0.35), 1e-6);
    EXPECT_NEAR(in.weight()[20], rangeWeight(testParams(), 2.0), 1e-6);
}

TEST(ProfileInterpreter, EmptyProfileIsFreeUpToTheMaximumRange)
{
    ProfileInterpreter in(testParams());
    in.interpret(std::vector<float>(40, -60.0f), 0.2);
    EXPECT_EQ(in.targetCount(), 0);
    EXPECT_NEAR(in.rEnd(), 39 * 0.2, 1e-12); // rangeMaxM 7.8 = bin 39
    EXPECT_NEAR(in.pMO()[0], 0.4, 1e-6);
    EXPECT_NEAR(in.pMF()[0], 0.55, 1e-6);
}

TEST(ProfileInterpreter, SkipsBinsNearerThanTheMinimumRange)
{
    MappingParams p = testParams();
    p.rangeMinM = 0.8;
    ProfileInterpreter in(p);
    auto db = twoTargets();
    db[2] = 0.0f; // a huge echo at 0.4 m, below the band edge
    in.interpret(db, 0.2);
    EXPECT_EQ(in.targetCount(), 2);
    EXPECT_NEAR(in.rStart(), 0.8, 1e-12);
}

TEST(ProfileInterpreter, ExtremeBinSizesReadNothingAndDoNotCrash)
{
    ProfileInterpreter in(testParams());
    const auto db = twoTargets();
    in.interpret(db, 1e-12); // every bin nearer than the minimum range... of 0 m: all valid but tiny
    EXPECT_LE(in.rEnd(), 40 * 1e-12);
    MappingParams p = testParams();
    p.rangeMinM = 0.8;
    ProfileInterpreter near(p);
    near.interpret(db, 1e-12); // all bins below 0.8 m
    EXPECT_EQ(near.entries(), 0);
    near.interpret(db, 1e6);   // only bin 0 in range: nothing to interpolate
    EXPECT_EQ(near.entries(), 0);
    near.interpret({}, 0.2);
    EXPECT_EQ(near.entries(), 0);
}
