// The configuration's JSON form: round trip, partial updates, and errors naming the key.
#include "configjson.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

using namespace radar;
using nlohmann::json;

TEST(ConfigJson, RoundTripKeepsEverySetting)
{
    RadarConfig c;
    c.dds.pattern = SweepPattern::Triangle;
    c.dds.slope = 64;
    c.adc.samples = 500;
    c.adc.divider = 4;
    c.processing.window = WindowKind::Blackman;
    c.processing.padding = 4;
    c.processing.ramps = RampProcessing::PerRamp;
    c.detector.mode = DetectorMode::Threshold;
    c.detector.cfarKind = CfarKind::OrderedStatistic;
    c.detector.thresholdDb = -42.5;
    const json j = toJson(c, 17);
    EXPECT_EQ(j["config_id"], 17);
    EXPECT_EQ(j["pattern"], "TRIANGLE");
    EXPECT_EQ(j["step"], derive(c).step);
    RadarConfig back;
    const auto errors = fromJson(json::parse(j.dump()), RadarConfig{}, back);
    ASSERT_TRUE(errors.empty()) << joinMessages(errors);
    EXPECT_EQ(back, c);
}

TEST(ConfigJson, PartialUpdateKeepsTheOtherKeys)
{
    RadarConfig base;
    base.adc.samples = 192;
    RadarConfig out;
    ASSERT_TRUE(fromJson(json{{"padding", 2}, {"window", "hann"}}, base, out).empty());
    EXPECT_EQ(out.adc.samples, 192);
    EXPECT_EQ(out.processing.padding, 2);
    EXPECT_EQ(out.processing.window, WindowKind::Hann);
}

TEST(ConfigJson, AcceptsShortFormsAndIntegralFloats)
{
    RadarConfig out;
    ASSERT_TRUE(fromJson(json{{"pattern", "TRI"}, {"window", "BLAC"}, {"samples", 192.0}}, RadarConfig{}, out).empty());
    EXPECT_EQ(out.dds.pattern, SweepPattern::Triangle);
    EXPECT_EQ(out.processing.window, WindowKind::Blackman);
    EXPECT_EQ(out.adc.samples, 192);
}

TEST(ConfigJson, BadInputNamesTheKeyAndChangesNothing)
{
    RadarConfig out;
    out.adc.samples = 100;
    const RadarConfig before = out;
    auto errors = fromJson(json{{"samples", "many"}}, RadarConfig{}, out);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0].field, "samples");
    EXPECT_NE(errors[0].message.find("expected an integer >= 16"), std::string::npos) << errors[0].message;
    errors = fromJson(json{{"sampels", 100}}, RadarConfig{}, out);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_NE(errors[0].message.find("unknown configuration key \"sampels\""), std::string::npos);
    errors = fromJson(json{{"samples", 288.5}}, RadarConfig{}, out);
    ASSERT_EQ(errors.size(), 1u);
    errors = fromJson(json{{"samples", 4096}}, RadarConfig{}, out); // valid type, invalid value
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_NE(errors[0].message.find("capture buffer"), std::string::npos);
    errors = fromJson(json{{"slope", 4294967424LL}}, RadarConfig{}, out); // would wrap to 128
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0].field, "slope");
    errors = fromJson(json::array(), RadarConfig{}, out);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(out, before);
}

TEST(ConfigJson, DerivedJsonHasTheProtocolKeys)
{
    const json j = toJson(derive(RadarConfig{}));
    for (const char *key : {"sweep_s", "bandwidth_hz", "carrier_hz", "sample_rate_hz", "fft_length", "bin_hz", "bin_m",
                            "range_min_m", "range_max_m", "capture_s", "ramps_per_capture"})
        EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_NEAR(j["bin_m"].get<double>(), 0.201, 0.0005);
}

namespace {

// Expects `j` refused with one error of `code` whose message holds `shown`; `out` unchanged.
void expectRefused(const json &j, int code, const std::string &shown)
{
    RadarConfig out;
    out.adc.samples = 100;
    const RadarConfig before = out;
    const auto errors = fromJson(j, RadarConfig{}, out);
    ASSERT_EQ(errors.size(), 1u) << joinMessages(errors);
    EXPECT_EQ(errors[0].scpiCode, code) << errors[0].message;
    EXPECT_NE(errors[0].message.find(shown), std::string::npos) << errors[0].message;
    EXPECT_LT(errors[0].message.size(), 300u);
    EXPECT_EQ(out, before);
}

std::string deepArray(std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

} // namespace

TEST(ConfigJson, IntegersBeyondTheFieldAreOutOfRangeNotWrapped)
{
    // Each names the value given, not what it would have become (INT_MAX, -1, 288).
    expectRefused(json{{"samples", 4294967584LL}}, -222, "samples: 4294967584 is not valid; expected an integer >= 16");
    expectRefused(json{{"samples", 1e10}}, -222, "samples: 10000000000.0 is not valid");
    expectRefused(json{{"samples", 18446744073709551615ULL}}, -222, "18446744073709551615");
    expectRefused(json{{"fstart", 18446744073709551615ULL}}, -222, "fstart: 18446744073709551615 is not valid");
    expectRefused(json::parse(R"({"divider": 18446744073709551616})"), -222, "divider: 1.8446744073709552e+19 is not valid");
    expectRefused(json{{"padding", -1e300}}, -222, "padding: -1e+300 is not valid");
}

TEST(ConfigJson, HugeAndDeepValuesGiveShortMessages)
{
    expectRefused(json{{"pattern", std::string(1 << 20, 'S')}}, -104, "pattern: \"SSSS");
    expectRefused(json{{std::string(1 << 20, 'k'), 1}}, -108, "unknown configuration key \"kkkk");
    // dump() of this value would overflow the stack; nlohmann builds it without recursion.
    expectRefused(json{{"samples", json::parse(deepArray(150000))}}, -104, "samples: [[[[");
}

TEST(ConfigJson, TextThatIsNotJsonIsRefusedWithItsPath)
{
    RadarConfig out;
    out.adc.samples = 100;
    const RadarConfig before = out;
    const auto check = [&](const std::string &text, const std::string &start) {
        const auto errors = fromJsonText(text, RadarConfig{}, out, "CONF:ALL");
        ASSERT_EQ(errors.size(), 1u) << text.substr(0, 60);
        EXPECT_EQ(errors[0].scpiCode, -224);
        EXPECT_EQ(errors[0].rule, "json");
        EXPECT_EQ(errors[0].message.rfind(start, 0), 0u) << errors[0].message;
        EXPECT_EQ(out, before);
    };
    check(R"({"samples": 1e400})", "samples: the number 1e400");
    check(R"({"threshold_db": -1e400})", "threshold_db: the number -1e400");
    check(R"({"samples": )" + deepArray(150000) + "}", "samples[0][0]");
    check(R"({"samples": 512,)", "CONF:ALL: not valid JSON");
    const auto ok = fromJsonText(R"({"samples": 512, "divider": 4, "config_id": 9, "step": 3})", RadarConfig{}, out);
    EXPECT_TRUE(ok.empty()) << joinMessages(ok);
    EXPECT_EQ(out.adc.samples, 512);
}
