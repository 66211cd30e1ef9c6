// The GUI's wording of core's validation errors: without a translation it must say exactly
// what core says, rule by rule, so the two can never drift apart.
#include "fielderrortext.h"

#include "configjson.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <functional>

using namespace radar;

TEST(FieldErrorText, EnglishEqualsCoreForEveryRule)
{
    const std::vector<std::function<void(RadarConfig &)>> spoilers = {
        [](RadarConfig &c) { c.dds.slope = 0; },
        [](RadarConfig &c) { c.dds.nincr = 5000; },
        [](RadarConfig &c) { c.dds.bandwidthHz = -1; },
        [](RadarConfig &c) { c.dds.bandwidthHz = 1e6; },
        [](RadarConfig &c) { c.dds.bandwidthHz = 300e6; },
        [](RadarConfig &c) { c.dds.fstart = 3932161; },
        [](RadarConfig &c) { c.adc.divider = 0; },
        [](RadarConfig &c) { c.adc.samples = 10; },
        [](RadarConfig &c) { c.adc.samples = 4096; },
        [](RadarConfig &c) { c.processing.padding = 0; },
        [](RadarConfig &c) { c.detector.thresholdDb = 99; },
        [](RadarConfig &c) { c.detector.guardCells = 40; },
        [](RadarConfig &c) { c.detector.trainingCells = 0; },
        [](RadarConfig &c) { c.detector.falseAlarmProbability = 0.9; },
        [](RadarConfig &c) { c.detector.osRank = 99; },
    };
    for (const auto &spoil : spoilers) {
        RadarConfig c;
        spoil(c);
        const auto errors = validate(c);
        ASSERT_FALSE(errors.empty());
        for (const FieldError &e : errors) {
            EXPECT_FALSE(e.rule.empty()) << e.message;
            EXPECT_EQ(widgets::FieldErrorText::text(e).toStdString(), e.message);
        }
    }
    RadarConfig out;
    for (const nlohmann::json &j : {nlohmann::json::array(), nlohmann::json{{"sampels", 1}}, nlohmann::json{{"samples", "x"}}}) {
        for (const FieldError &e : fromJson(j, RadarConfig{}, out))
            EXPECT_EQ(widgets::FieldErrorText::text(e).toStdString(), e.message);
    }
}

TEST(FieldErrorText, UnknownRuleFallsBackToCoreEnglish)
{
    FieldError e{"samples", -222, "something new", "a_rule_of_tomorrow", {}};
    EXPECT_EQ(widgets::FieldErrorText::text(e), QStringLiteral("something new"));
}
