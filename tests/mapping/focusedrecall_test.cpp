// The focused algorithm's recall rules against hand-computed cases: the misses a cell had
// before its first echo (missarc.h: the arc of their directions; the first echo keeps them by
// the angle to it), an echo from another face than the cell's normal (echoprior.h) and the
// wall square to the boresight across its strip of the beam before the views can tell a
// bearing (squarewall.h: the drive's first views).

#include "echoprior.h"
#include "focusedmapper.h"
#include "mapgrid.h"
#include "mappingparams.h"
#include "missarc.h"
#include "squarewall.h"
#include "synthetic.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <numbers>
#include <utility>

using namespace radar::mapping;
using namespace radar::mapping::test;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
} // namespace

TEST(MissArc, SectorsOfThirtyDegreesAndTheDistanceToTheNearest)
{
    EXPECT_EQ(missSector(0.0), 0);
    EXPECT_EQ(missSector(29.9 * kDeg), 0);
    EXPECT_EQ(missSector(30.1 * kDeg), 1);
    EXPECT_EQ(missSector(-std::numbers::pi / 2), 9);         // -90 deg = 270 deg
    EXPECT_EQ(missSector(2 * std::numbers::pi + 0.01), 0);   // wraps
    EXPECT_EQ(missSector(-0.001), 11);
    std::uint16_t b = 3; // both seen flags, no miss recorded
    EXPECT_EQ(missSectorDistanceDeg(b, 1.0), -1);
    b |= missSectorBit(missSector(185 * kDeg)); // [180, 210)
    EXPECT_EQ(b & 3, 3);
    EXPECT_EQ(b & ~kMissSectorMask & ~3, 0); // nothing outside its bits
    EXPECT_EQ(missSectorDistanceDeg(b, 200 * kDeg), 0);
    EXPECT_NEAR(missSectorDistanceDeg(b, 270 * kDeg), 60, 1e-9);  // from the edge at 210
    EXPECT_NEAR(missSectorDistanceDeg(b, 100 * kDeg), 80, 1e-9);  // from the edge at 180
    b |= missSectorBit(missSector(350 * kDeg)); // [330, 360)
    EXPECT_NEAR(missSectorDistanceDeg(b, 270 * kDeg), 60, 1e-9);  // both 60 away
    EXPECT_NEAR(missSectorDistanceDeg(b, 10 * kDeg), 10, 1e-9);   // across 0 deg
    EXPECT_NEAR(missSectorDistanceDeg(b, -30.5 * kDeg), 0.5, 1e-9); // 329.5 deg: 0.5 before 330
}

TEST(SquareWall, SpanIsWhereTheWallsRangeStaysWithinABin)
{
    // acos(r / (r + bin)): 7.5 m with 0.19 m bins 12.76 deg; 20 m 7.87 deg; 1.5 m would be
    // 27.4 deg, held to the 13 deg half width.
    EXPECT_NEAR(squareWallHalfSpan(7.5, 0.19, 13 * kDeg) / kDeg, 12.76, 0.01);
    EXPECT_NEAR(squareWallHalfSpan(20.0, 0.19, 13 * kDeg) / kDeg, 7.87, 0.01);
    EXPECT_DOUBLE_EQ(squareWallHalfSpan(1.5, 0.19, 13 * kDeg), 13 * kDeg);
    EXPECT_EQ(squareWallHalfSpan(0.0, 0.19, 13 * kDeg), 0.0);
}

TEST(SquareWall, PlacesTheLinePerpendicularToTheBoresightAcrossTheSpan)
{
    // Sensor at the origin looking +y, wall at 5 m, span 10 deg (0.88 m either side), 1.0 at
    // the line. Cell rows centred 4.975 and 5.025 m are 0.025 m = 0.667 sigma (0.0375 m) off
    // it: exp(-0.222) = 0.801 of the evidence, wherever the span holds them; 4.925 m is 2
    // sigma off (0.135); 5.125 m is 4 sigma off (skipped). Beyond the span's end the angle
    // falls off by 1 deg sigma: x = 1.225 m is atan(1.225 / 4.975) = 13.8 deg, far outside.
    MapGrid g(0.05, 64, MapGrid::Occupancy | MapGrid::Normals | MapGrid::Scanned, 0.0f);
    g.ensure({-64, 0, 63, 127});
    BeamShape beam;
    beam.headingRad = std::numbers::pi / 2;
    beam.halfWidthRad = 13 * kDeg;
    SquareWall w;
    w.rangeM = 5.0;
    w.halfSpanRad = 10 * kDeg;
    w.logOdds = 1.0;
    EXPECT_GT(placeSquareWall(g, beam, w), 0);
    auto at = [&](double x, double y) { return g.index(g.worldCell(x), g.worldCell(y)); };
    for (double x : {-0.825, -0.425, 0.025, 0.425, 0.825}) {
        EXPECT_NEAR(g.occupancy()[at(x, 4.975)], 0.801, 0.001) << x;
        EXPECT_NEAR(g.occupancy()[at(x, 5.025)], 0.801, 0.001) << x;
        EXPECT_NEAR(g.occupancy()[at(x, 4.925)], 0.135, 0.001) << x;
        EXPECT_EQ(g.occupancy()[at(x, 5.125)], 0.0f) << x;
        // The line's normal, towards the sensor, weighted like the evidence.
        EXPECT_NEAR(g.normalY()[at(x, 4.975)], -0.801, 0.001) << x;
        EXPECT_NEAR(g.normalX()[at(x, 4.975)], 0.0, 1e-6) << x;
        EXPECT_EQ(g.scanned()[at(x, 4.975)], 1) << x;
    }
    EXPECT_EQ(g.occupancy()[at(1.225, 4.975)], 0.0f);
    EXPECT_EQ(g.occupancy()[at(-1.225, 4.975)], 0.0f);
    // Clamped at the bound.
    w.logOdds = 10.0;
    placeSquareWall(g, beam, w);
    EXPECT_FLOAT_EQ(g.occupancy()[at(0.025, 4.975)], w.maxLogOdds);
}

namespace {

// A drive along a wall 6 m away that starts at x = 0, its sensor looking at the wall: the
// wall at x < -0.4 m is only ever in the first views' beams, through their left flank.
MapSnapshot startOfADrive(const MappingParams &params)
{
    const GroundTruth truth = {wall(-10.0, 6.0, 10.0, 6.0)};
    IdealProfiler prof(truth, {});
    auto mapper = makeMapper(Algorithm::Focused, params);
    mapDrive(*mapper, prof, straightDrive(0, 0, 2.0, 0, 90.0, 1001)); // 2 mm a frame
    return mapper->snapshot();
}

} // namespace

TEST(FocusedMapper, TheDrivesFirstViewsPlaceTheWallAcrossTheBeam)
{
    // At 6 m with 0.2013 m bins the strip is acos(6 / 6.2013) = 14.6 deg, held to the half
    // width of 13 deg: the first view's beam meets the wall from x = -1.385 m to 1.385 m.
    // Until four views have had the echo (the history keeps one per 2 cm: 8 cm of the drive)
    // the wall is placed across it; after that only where the fit or the boresight puts it.
    const MapSnapshot with = startOfADrive(MappingParams{});
    for (double x : {-1.2, -0.9, -0.6})
        EXPECT_GT(occupancyAt(with, x, 6.0), 0.65) << x;
    EXPECT_LT(occupancyAt(with, -1.7, 6.0), 0.65); // beyond the strip
    MappingParams off;
    off.focusStartSpanShare = 0;
    const MapSnapshot without = startOfADrive(off);
    for (double x : {-1.2, -0.9, -0.6})
        EXPECT_LT(occupancyAt(without, x, 6.0), 0.65) << x;
    // Where the boresight passed, both have the wall.
    EXPECT_GT(occupancyAt(with, 1.0, 6.0), 0.65);
    EXPECT_GT(occupancyAt(without, 1.0, 6.0), 0.65);
}

namespace {

enum class MissFrom { West, South, SouthFlank, WestAfterAnEcho };

// Cell (0.025, 5.025) after misses from `from` (a view looking at it from that side, the
// scene then holding only a wall 4 m behind it), then 4 cm of a drive that sees a wall there
// head-on from the south (5 m away). Returns its p.
double afterMissesThenEcho(const MappingParams &params, MissFrom from)
{
    auto mapper = makeMapper(Algorithm::Focused, params);
    // An echo from the west first (a wall's edge at x = 0.025 seen head-on from x = -5 m):
    // the cell has a normal (180 deg) before the misses.
    if (from == MissFrom::WestAfterAnEcho) {
        IdealProfiler prof({wall(0.025, 4.0, 0.025, 6.0)}, {});
        mapDrive(*mapper, prof, straightDrive(-5.0, 4.9, -5.0, 5.1, 0.0, 101));
        from = MissFrom::West;
    }
    // The misses: 1 m of a drive looking along y = 5 from the west (heading 0), at it from the
    // south (heading 90, as the echo will), or from the south with the boresight turned 12.5
    // deg west (the drive along the line of sight x = 0: the cell 12.6-12.8 deg off the
    // boresight, inside the 13 deg half width), with nothing in front of the far wall.
    {
        const GroundTruth empty = {from == MissFrom::West ? wall(4.0, 0.0, 4.0, 10.0) : wall(-5.0, 9.0, 5.0, 9.0)};
        IdealProfiler prof(empty, {});
        mapDrive(*mapper, prof,
                 from == MissFrom::West    ? straightDrive(-5.0, 4.5, -5.0, 5.5, 0.0, 501)
                 : from == MissFrom::South ? straightDrive(-0.5, -0.5, 0.5, -0.5, 90.0, 501)
                                           : straightDrive(0.0, -1.5, 0.0, -0.5, 102.5, 501));
    }
    const GroundTruth truth = {wall(-3.0, 5.0, 3.0, 5.0)};
    IdealProfiler prof(truth, {});
    mapDrive(*mapper, prof, straightDrive(0.0, 0.0, 0.04, 0.0, 90.0, 21));
    return occupancyAt(mapper->snapshot(), 0.025, 5.025);
}

} // namespace

TEST(FocusedMapper, MissesBeforeTheFirstEchoKeepOnlyWhatCouldHaveSeenIt)
{
    // Misses from the west (the cell's direction to those sensors 174-186 deg: the sectors
    // [150, 180) and [180, 210)) take the cell to the free bound (p 0.12); its first echo
    // comes from the south (270 deg), 60 deg from the nearest sector's edge, so they keep
    // exp(-ln 2 (60 / 30)^2) = 0.0625 of their weight and 4 cm of the drive along the wall
    // (21 frames, two views' worth) make it
    // occupied (p 0.79). Without the rule the same frames leave it at 0.36; misses from the
    // south, where the echo comes from, are kept either way (0.31).
    MappingParams params;
    const double west = afterMissesThenEcho(params, MissFrom::West);
    EXPECT_GT(west, 0.65);
    const double south = afterMissesThenEcho(params, MissFrom::South);
    EXPECT_LT(south, 0.65);
    params.focusMissArcDeg = 0;
    EXPECT_LT(afterMissesThenEcho(params, MissFrom::West), 0.65);
    EXPECT_NEAR(afterMissesThenEcho(params, MissFrom::South), south, 1e-6);
}

TEST(FocusedMapper, MissesOnlyThroughTheBeamsFlankBeforeTheFirstEchoCountHalf)
{
    // Misses from the south through the beam's flank only (12.6-12.8 deg off the boresight,
    // beyond focusFlankMissDeg = 12) take the cell to the free bound L = logit(0.12) = -2.0,
    // from the sector the echo comes from, so the arc keeps them all; but a surface there would
    // have answered only where the boresight met it, so the first echo keeps half of them
    // (-1.0) and the same frames as above lift the cell higher than after head-on misses.
    MappingParams params;
    const double south = afterMissesThenEcho(params, MissFrom::South);
    const double flank = afterMissesThenEcho(params, MissFrom::SouthFlank);
    params.focusFlankMissShare = 1;
    const double flankOff = afterMissesThenEcho(params, MissFrom::SouthFlank);
    EXPECT_NEAR(afterMissesThenEcho(params, MissFrom::South), south, 1e-6); // head-on: unchanged
    EXPECT_NEAR(flankOff, south, 0.06); // both from about the free bound
    // The echo's 21 frames add logit(south) - logit(0.12) to both; with half the misses kept
    // the cell starts 1.0 higher.
    auto logit = [](double p) { return std::log(p / (1 - p)); };
    EXPECT_NEAR(logit(flank) - logit(flankOff), -0.5 * logit(0.12), 0.1) << flank << " " << flankOff;
}

TEST(EchoPrior, AnotherFaceKeepsTheFreeEvidenceByTheNormalsLobe)
{
    // Below focusOtherFaceDeg (26) all is kept; beyond it exp(-ln 2 (phi / 13)^2): 0.0249 at
    // 30 deg, 3.6e-15 at 90 deg (a face at right angles keeps nothing).
    MappingParams p;
    EXPECT_EQ(otherFaceShare(20.0, p), 1.0);
    EXPECT_EQ(otherFaceShare(25.9, p), 1.0);
    EXPECT_NEAR(otherFaceShare(30.0, p), std::exp(-std::log(2.0) * (30.0 / 13) * (30.0 / 13)), 1e-12);
    EXPECT_NEAR(otherFaceShare(30.0, p), 0.0249, 0.0001);
    EXPECT_LT(otherFaceShare(90.0, p), 1e-14);
    // The normal (-5, 0) points west; an echo from the south (the cell's direction to the
    // sensor 270 deg) is 90 deg from it, one from 200 deg is 20 deg from it.
    EXPECT_NEAR(otherFacePrior(-2.0f, -5.0f, 0.0f, 0.0, -1.0, p), 0.0f, 1e-12);
    EXPECT_EQ(otherFacePrior(-2.0f, -5.0f, 0.0f, std::cos(200 * kDeg), std::sin(200 * kDeg), p), -2.0f);
    EXPECT_NEAR(otherFacePrior(-2.0f, -5.0f, 0.0f, std::cos(210 * kDeg), std::sin(210 * kDeg), p), -2.0 * 0.0249, 0.0002);
    EXPECT_EQ(otherFacePrior(-2.0f, 0.0f, 0.0f, 0.0, -1.0, p), -2.0f); // no normal: not this rule's
    p.focusOtherFaceDeg = 0;
    EXPECT_EQ(otherFaceShare(90.0, p), 1.0);
    EXPECT_EQ(otherFacePrior(-2.0f, -5.0f, 0.0f, 0.0, -1.0, p), -2.0f);
}

TEST(FocusedMapper, AnEchoFromAnotherFaceKeepsOnlyTheMissesThatCouldHaveSeenIt)
{
    // A weak face first: an echo from the west gives the cell its normal (180 deg), then the
    // misses from the west take it to the free bound, weighed fully by that normal. The echo
    // from the south is 90 deg from the normal: it keeps none of them, and the same 21 frames
    // that lift a cell missed from the west before its first echo (p 0.79) make this one
    // occupied too (0.79). Without the rule it stays at 0.34.
    MappingParams params;
    const double with = afterMissesThenEcho(params, MissFrom::WestAfterAnEcho);
    EXPECT_GT(with, 0.65);
    EXPECT_GE(with, afterMissesThenEcho(params, MissFrom::West) - 0.01);
    params.focusOtherFaceDeg = 0;
    const double without = afterMissesThenEcho(params, MissFrom::WestAfterAnEcho);
    EXPECT_LT(without, 0.5) << without;
}

TEST(FocusedMapper, RecallRuleParametersAreValidated)
{
    MappingParams p;
    std::string error;
    for (auto [key, bad] : {std::pair{"focusMissArcDeg", -1.0}, std::pair{"focusMissArcDeg", 181.0},
                            std::pair{"focusStartSpanShare", -0.5}, std::pair{"focusStartSpanShare", 11.0},
                            std::pair{"focusFlankMissDeg", -1.0}, std::pair{"focusFlankMissDeg", 91.0},
                            std::pair{"focusFlankMissShare", -0.1}, std::pair{"focusFlankMissShare", 1.5},
                            std::pair{"focusOtherFaceDeg", -1.0}, std::pair{"focusOtherFaceDeg", 181.0}}) {
        EXPECT_FALSE(paramsFromJson(nlohmann::json{{key, bad}}, p, error)) << key << " " << bad;
        EXPECT_NE(error.find(key), std::string::npos) << error;
    }
    EXPECT_DOUBLE_EQ(p.focusMissArcDeg, 30.0); // unchanged by the refused values
    EXPECT_TRUE(paramsFromJson(nlohmann::json{{"focusMissArcDeg", 0.0}, {"focusStartSpanShare", 0.0}}, p, error)) << error;
    EXPECT_EQ(p.focusMissArcDeg, 0.0);
    EXPECT_EQ(p.focusStartSpanShare, 0.0);
    EXPECT_EQ(paramsToJson(MappingParams{})["focusMissArcDeg"], 30.0);
    EXPECT_EQ(paramsToJson(MappingParams{})["focusFlankMissDeg"], 12.0);
    EXPECT_EQ(paramsToJson(MappingParams{})["focusFlankMissShare"], 0.5);
    EXPECT_EQ(paramsToJson(MappingParams{})["focusOtherFaceDeg"], 26.0);
}
