// The procedures' parameters: cli.md's defaults, bad input named by its option, and what the
// default runs are expected to take.

#include "beamprocedure.h"
#include "materialsprocedure.h"
#include "procedureparams.h"
#include "rangeprocedure.h"
#include "scriptedinstrument.h"
#include "visibilityprocedure.h"

#include "derivedparams.h"

#include <gtest/gtest.h>

using namespace radar;
using namespace radar::characterization;

TEST(ProcedureParams, SweepParsesRangesAndSingleValues)
{
    Sweep s;
    std::string error;
    ASSERT_TRUE(Sweep::parse("-40:40:1", "--pan", s, error)) << error;
    EXPECT_EQ(s.values().size(), 81u);
    EXPECT_DOUBLE_EQ(s.values().front(), -40.0);
    EXPECT_DOUBLE_EQ(s.values().back(), 40.0);
    ASSERT_TRUE(Sweep::parse("0.5:6:0.01", "--from", s, error)) << error;
    EXPECT_EQ(s.values().size(), 551u); // no step lost to rounding
    EXPECT_NEAR(s.values().back(), 6.0, 1e-12);
    ASSERT_TRUE(Sweep::parse("7", "--tilt", s, error));
    EXPECT_EQ(s.values(), std::vector<double>{7.0});
}

TEST(ProcedureParams, BadSweepsNameTheOption)
{
    Sweep s{1, 2, 3};
    std::string error;
    for (const char *bad : {"10:-10:1", "-10:10:0", "-10:10:-1", "a:b:c", "1:2", "", "1e400:2:1"}) {
        EXPECT_FALSE(Sweep::parse(bad, "--pan", s, error)) << bad;
        EXPECT_EQ(error.rfind("--pan", 0), 0u) << error;
    }
    EXPECT_DOUBLE_EQ(s.from, 1.0); // unchanged
    EXPECT_NE((Sweep{-10, 10, 0}.validate("--angles")).find("step must be positive"), std::string::npos);
}

TEST(ProcedureParams, DefaultsAreTheContractsAndBadCountsAreRefused)
{
    BeamParams beam;
    EXPECT_EQ(beam.pan.values().size(), 81u);
    EXPECT_EQ(beam.perNode, 10);
    EXPECT_EQ(beam.validate(), "");
    beam.perNode = 0;
    EXPECT_EQ(beam.validate().rfind("--per-node", 0), 0u);
    RangeParams range;
    EXPECT_EQ(range.validate().rfind("--target-distance", 0), 0u); // required
    range.targetDistanceM = 6.5;
    EXPECT_EQ(range.validate(), "");
    EXPECT_EQ(range.trueRange.values().size(), 551u);
    range.perStep = -1;
    EXPECT_EQ(range.validate().rfind("--per-step", 0), 0u);
    MaterialsParams materials;
    materials.samples = {"glass", ""};
    EXPECT_EQ(materials.validate().rfind("--samples", 0), 0u);
    VisibilityParams visibility;
    EXPECT_EQ(visibility.validate(), "");
    visibility.distanceM = 0;
    EXPECT_EQ(visibility.validate().rfind("--distance", 0), 0u);
}

TEST(ProcedureParams, ThesisTableHasEveryBuiltinSample)
{
    for (const std::string &name : builtinSamples()) {
        const ThesisMaterial *m = thesisMaterial(name);
        ASSERT_NE(m, nullptr) << name;
        EXPECT_LT(m->transmittanceDb, 0.0) << name;
    }
    EXPECT_DOUBLE_EQ(thesisMaterial("air")->reflectivityDb, -5.963);
    EXPECT_EQ(thesisMaterial("unobtainium"), nullptr);
}

TEST(ProcedureParams, DefaultDurationsAtTheModulesPace)
{
    // Issue 12: the default horizontal cross-section (81 nodes, 10 frames) in under a minute.
    test::ScriptedInstrument inst;
    const double period = derive(RadarConfig{}).framePeriodS;
    BeamParams horizontal;
    horizontal.tilt = {0, 0, 1};
    const double beamS = BeamProcedure(inst, horizontal).estimatedSeconds(period);
    EXPECT_LT(beamS, 60.0);
    EXPECT_GT(beamS, 81 * 10 * period); // at least the frames themselves
    RangeParams range;
    range.targetDistanceM = 6.5;
    MaterialsParams materials;
    materials.samples = builtinSamples();
    RecordProperty("frame_period_s", std::to_string(period));
    RecordProperty("beam_horizontal_s", std::to_string(beamS));
    RecordProperty("beam_mesh_s", std::to_string(BeamProcedure(inst, BeamParams{}).estimatedSeconds(period)));
    RecordProperty("range_s", std::to_string(RangeProcedure(inst, range).estimatedSeconds(period)));
    RecordProperty("materials_s", std::to_string(MaterialsProcedure(inst, materials).estimatedSeconds(period)));
    RecordProperty("visibility_s", std::to_string(VisibilityProcedure(inst, VisibilityParams{}).estimatedSeconds(period)));
}
