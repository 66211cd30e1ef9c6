// Validation rejects each bad field with a message that names it and what is allowed.
#include "derivedparams.h"
#include "validation.h"

#include <gtest/gtest.h>

#include <functional>

using namespace radar;

namespace {

struct BadField {
    const char *name;
    std::function<void(RadarConfig &)> spoil;
    const char *field;
    int code;
    const char *messagePart;
};

class ValidationRejects : public ::testing::TestWithParam<BadField> {};

} // namespace

TEST(Validation, DefaultConfigurationIsValid)
{
    EXPECT_TRUE(validate(RadarConfig{}).empty());
}

TEST_P(ValidationRejects, FieldWithItsMessage)
{
    RadarConfig c;
    GetParam().spoil(c);
    const auto errors = validate(c);
    ASSERT_EQ(errors.size(), 1u) << joinMessages(errors);
    EXPECT_EQ(errors[0].field, GetParam().field);
    EXPECT_EQ(errors[0].scpiCode, GetParam().code);
    EXPECT_NE(errors[0].message.find(GetParam().messagePart), std::string::npos) << errors[0].message;
}

INSTANTIATE_TEST_SUITE_P(
    EveryField, ValidationRejects,
    ::testing::Values(
        BadField{"SlopeZero", [](RadarConfig &c) { c.dds.slope = 0; }, "slope", -222, "SLOPE 0 is out of range; allowed 1 to 1023"},
        BadField{"SlopeHigh", [](RadarConfig &c) { c.dds.slope = 1024; }, "slope", -222, "allowed 1 to 1023"},
        BadField{"NincrHigh", [](RadarConfig &c) { c.dds.nincr = 4096; }, "nincr", -222, "NINCR 4096 is out of range; allowed 1 to 4095"},
        BadField{"BandwidthNegative", [](RadarConfig &c) { c.dds.bandwidthHz = -1; }, "bandwidth_hz", -222, "positive"},
        BadField{"BandwidthTooWide", [](RadarConfig &c) { c.dds.bandwidthHz = 300e6; }, "bandwidth_hz", -222, "250 MHz ISM band"},
        BadField{"BandwidthBelowOneStep", [](RadarConfig &c) { c.dds.bandwidthHz = 1e6; }, "bandwidth_hz", -221, "STEP 0"},
        BadField{"FstartBelowBand", [](RadarConfig &c) { c.dds.fstart = 3932159; }, "fstart", -222, "outside the 24.000-24.250 GHz band"},
        BadField{"FstartPushesSweepAboveBand", [](RadarConfig &c) { c.dds.fstart = 3932161; }, "fstart", -221, "allowed FSTART 3932160 to 3932160"},
        BadField{"DividerZero", [](RadarConfig &c) { c.adc.divider = 0; }, "divider", -222, "divider 0 is out of range; allowed 1 to 512"},
        BadField{"DividerHigh", [](RadarConfig &c) { c.adc.divider = 513; }, "divider", -222, "allowed 1 to 512"},
        BadField{"SamplesFew", [](RadarConfig &c) { c.adc.samples = 15; }, "samples", -222, "below the minimum of 16"},
        BadField{"SamplesOverflowBuffer", [](RadarConfig &c) { c.adc.samples = 4096; }, "samples", -222,
                 "samples 4096 x divider 8 = 32768 exceeds the 16384-sample capture buffer"},
        BadField{"PaddingZero", [](RadarConfig &c) { c.processing.padding = 0; }, "padding", -222, "padding 0 is out of range; allowed 1 to 16"},
        BadField{"PaddingHigh", [](RadarConfig &c) { c.processing.padding = 17; }, "padding", -222, "allowed 1 to 16"},
        BadField{"ThresholdHuge", [](RadarConfig &c) { c.detector.thresholdDb = 80; }, "threshold_db", -222, "allowed -200 dB to 50 dB"},
        BadField{"GuardHigh", [](RadarConfig &c) { c.detector.guardCells = 33; }, "guard_cells", -222, "allowed 0 to 32"},
        BadField{"TrainingZero", [](RadarConfig &c) { c.detector.trainingCells = 0; }, "training_cells", -222, "allowed 1 to 64"},
        BadField{"PfaOne", [](RadarConfig &c) { c.detector.falseAlarmProbability = 1.0; }, "pfa", -222, "false-alarm probability 1 is out of range"},
        BadField{"OsRankHigh", [](RadarConfig &c) { c.detector.osRank = 17; }, "os_rank", -222, "allowed 0 to 16"}),
    [](const ::testing::TestParamInfo<BadField> &info) { return info.param.name; });

TEST(Validation, ReportsEveryBadFieldAtOnce)
{
    RadarConfig c;
    c.dds.slope = 0;
    c.adc.divider = 0;
    c.processing.padding = 99;
    const auto errors = validate(c);
    ASSERT_EQ(errors.size(), 3u);
    EXPECT_EQ(joinMessages(errors).find("SLOPE"), 0u);
}

TEST(Validation, LimitsOfTheBandFollowTheBandwidth)
{
    EXPECT_EQ(ConfigLimits::fstartMin(), 3932160);
    EXPECT_EQ(ConfigLimits::fstartMax(250e6), 3932160);
    EXPECT_EQ(ConfigLimits::fstartMax(125e6), 3932160 + 20480);
    RadarConfig c;
    c.dds.bandwidthHz = 125e6;
    c.dds.fstart = ConfigLimits::fstartMax(derive(c).bandwidthHz);
    EXPECT_TRUE(validate(c).empty()) << joinMessages(validate(c));
}

TEST(Validation, ErrorsCarryTheirRuleAndArgumentsForTranslation)
{
    RadarConfig c;
    c.adc.samples = 4096;
    auto errors = validate(c);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0].rule, "buffer");
    EXPECT_EQ(errors[0].args, (std::vector<std::string>{"4096", "8", "32768", "16384", "2048", "8"}));
    c = RadarConfig{};
    c.dds.slope = 2000;
    errors = validate(c);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0].rule, "range");
    EXPECT_EQ(errors[0].args, (std::vector<std::string>{"SLOPE", "2000", "1", "1023"}));
}
