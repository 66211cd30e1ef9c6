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
