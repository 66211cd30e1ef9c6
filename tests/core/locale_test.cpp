// Core's texts under a Czech locale (decimal comma), as the workbench's built-in server runs
// under QApplication's locale: every number they hold is written with a decimal point.
#include "configjson.h"
#include "derivedparams.h"
#include "validation.h"

#include "localeguard.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <regex>

using namespace radar;

namespace {

// "3,5" or "2,48": a number written with a decimal comma.
bool hasDecimalComma(const std::string &text)
{
    return std::regex_search(text, std::regex("[0-9],[0-9]"));
}

} // namespace

TEST(CzechLocale, DerivedWarningsUseADecimalPoint)
{
    test::CzechLocale czech;
    ASSERT_TRUE(czech.active()) << "cs_CZ.UTF-8 is not installed (scripts/install-deps.sh generates it)";
    RadarConfig c;
    c.adc.samples = 240; // 2.48 ramps
    const DerivedParams d = derive(c);
    ASSERT_EQ(d.warnings.size(), 1u);
    EXPECT_NE(d.warnings[0].find("2.48 ramps"), std::string::npos) << d.warnings[0];
    const std::string answer = toJson(d).dump(); // the CONFigure:DERived? answer
    EXPECT_FALSE(hasDecimalComma(answer)) << answer;
}

TEST(CzechLocale, ValidationMessagesUseADecimalPoint)
{
    test::CzechLocale czech;
    ASSERT_TRUE(czech.active());
    RadarConfig c;
    c.dds.bandwidthHz = 300.5e6;
    c.detector.falseAlarmProbability = 0.75;
    c.dds.fstart = 3932159;
    const auto errors = validate(c);
    ASSERT_FALSE(errors.empty());
    const std::string text = joinMessages(errors);
    EXPECT_NE(text.find("probability 0.75 is out of range"), std::string::npos) << text;
    EXPECT_FALSE(hasDecimalComma(text)) << text;
    for (const FieldError &e : errors)
        for (const std::string &arg : e.args)
            EXPECT_FALSE(hasDecimalComma(arg)) << arg;
    c = RadarConfig{};
    c.dds.fstart = 3932159;
    const std::string band = joinMessages(validate(c));
    EXPECT_NE(band.find("GHz"), std::string::npos) << band;
    EXPECT_FALSE(hasDecimalComma(band)) << band;
}

TEST(CzechLocale, ConfigurationJsonReadsAndWritesTheSame)
{
    test::CzechLocale czech;
    ASSERT_TRUE(czech.active());
    RadarConfig out;
    const auto errors = fromJsonText(R"({"threshold_db": -42.5, "pfa": 0.0025})", RadarConfig{}, out);
    ASSERT_TRUE(errors.empty()) << joinMessages(errors);
    EXPECT_EQ(out.detector.thresholdDb, -42.5);
    EXPECT_FALSE(hasDecimalComma(toJson(out).dump()));
}
