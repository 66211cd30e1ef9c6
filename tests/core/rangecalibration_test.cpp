// The range calibration file (strict JSON, every bad input named) and its inverse, in closed form.
#include "rangecalibration.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

using namespace radar;

namespace {

RangeCalibration sample()
{
    RangeCalibration c;
    c.scale = 1.02;
    c.offsetM = 0.05;
    c.scaleStd = 0.0004;
    c.offsetStdM = 0.0021;
    c.points = 380;
    c.date = "2026-12-15T10:02:11Z";
    c.server = "IGEP,Radar Lambda (simulator),0,1.0";
    c.config = {{"adc", {{"samples", 1024}}}};
    return c;
}

std::string errorOf(const nlohmann::json &json)
{
    RangeCalibration out = sample();
    out.scale = 1.5;
    std::string error;
    EXPECT_FALSE(rangeCalibrationFromJson(json, out, error)) << json.dump();
    EXPECT_EQ(out.scale, 1.5) << "a refused file changes nothing";
    return error;
}

std::filesystem::path tempPath(const std::string &name)
{
    return std::filesystem::temp_directory_path() / ("rangecal-" + std::to_string(::getpid()) + "-" + name);
}

} // namespace

TEST(RangeCalibration, ApplyIsTheFitsInverseInClosedForm)
{
    const RangeCalibration c = sample();
    for (double trueM : {0.0, 1.0, 2.7, 6.4, 12.0}) {
        const double measured = c.scale * trueM + c.offsetM;
        EXPECT_NEAR(c.apply(measured), trueM, 1e-12);
    }
    EXPECT_DOUBLE_EQ(c.apply(3.0), (3.0 - 0.05) / 1.02);
    EXPECT_DOUBLE_EQ(RangeCalibration{}.apply(4.25), 4.25) << "the identity by default";
    // The error propagates as sqrt((so/s)^2 + ((m-o)/s^2 ss)^2).
    const double m = 5.0;
    const double expected = std::hypot(0.0021 / 1.02, (m - 0.05) / (1.02 * 1.02) * 0.0004);
    EXPECT_NEAR(c.applyStdM(m), expected, 1e-15);
}

TEST(RangeCalibration, JsonRoundTripKeepsEveryField)
{
    const RangeCalibration c = sample();
    RangeCalibration back;
    std::string error;
    ASSERT_TRUE(rangeCalibrationFromText(rangeCalibrationText(c), back, error)) << error;
    EXPECT_DOUBLE_EQ(back.scale, c.scale);
    EXPECT_DOUBLE_EQ(back.offsetM, c.offsetM);
    EXPECT_DOUBLE_EQ(back.scaleStd, c.scaleStd);
    EXPECT_DOUBLE_EQ(back.offsetStdM, c.offsetStdM);
    EXPECT_EQ(back.points, c.points);
    EXPECT_EQ(back.date, c.date);
    EXPECT_EQ(back.server, c.server);
    EXPECT_EQ(back.config, c.config);
}

TEST(RangeCalibration, FileSaveLoadRoundTripAndAFailedSaveKeepsTheOldFile)
{
    const auto path = tempPath("cal.json");
    std::string error;
    ASSERT_TRUE(saveRangeCalibration(path.string(), sample(), error)) << error;
    RangeCalibration back;
    ASSERT_TRUE(loadRangeCalibration(path.string(), back, error)) << error;
    EXPECT_DOUBLE_EQ(back.scale, 1.02);
    EXPECT_FALSE(std::filesystem::exists(path.string() + ".part"));
    // A fit outside the limits is refused at save, and the file there stays as it was.
    RangeCalibration bad = sample();
    bad.scale = 3.0;
    EXPECT_FALSE(saveRangeCalibration(path.string(), bad, error));
    EXPECT_NE(error.find("\"scale\""), std::string::npos) << error;
    ASSERT_TRUE(loadRangeCalibration(path.string(), back, error)) << error;
    EXPECT_DOUBLE_EQ(back.scale, 1.02);
    std::filesystem::remove(path);
    EXPECT_FALSE(loadRangeCalibration(path.string(), back, error));
    EXPECT_NE(error.find("cannot open"), std::string::npos) << error;
    EXPECT_NE(error.find(path.string()), std::string::npos) << error;
    EXPECT_FALSE(saveRangeCalibration("/nonexistent-folder/cal.json", sample(), error));
    EXPECT_NE(error.find("/nonexistent-folder/cal.json"), std::string::npos) << error;
}

TEST(RangeCalibration, EveryBadInputIsRefusedNamingTheKeyAndWhatIsAllowed)
{
    const nlohmann::json good = toJson(sample());
    auto with = [&](const char *key, nlohmann::json value) {
        nlohmann::json j = good;
        j[key] = std::move(value);
        return j;
    };
    auto without = [&](const char *key) {
        nlohmann::json j = good;
        j.erase(key);
        return j;
    };
    struct Case {
        nlohmann::json json;
        std::vector<std::string> words;
    };
    const std::vector<Case> cases = {
        {nlohmann::json::array(), {"JSON object", "scale"}},
        {with("extra", 1), {"unknown key \"extra\"", "allowed are", "offset_m"}},
        {without("scale"), {"\"scale\" is missing"}},
        {without("config"), {"\"config\" is missing"}},
        {with("format", "other"), {"\"format\"", "radar-range-calibration"}},
        {with("version", 2), {"\"version\"", "allowed is 1"}},
        {with("version", "1"), {"\"version\""}},
        {with("scale", "1.02"), {"\"scale\" must be a number"}},
        {with("scale", 0.0), {"\"scale\"", "0.5 to 2"}},
        {with("scale", -1.0), {"\"scale\"", "0.5 to 2"}},
        {with("scale", 0.49), {"\"scale\"", "0.5 to 2"}},
        {with("scale", 2.01), {"\"scale\"", "0.5 to 2"}},
        {with("offset_m", 2.5), {"\"offset_m\"", "-2 to 2"}},
        {with("offset_m", nullptr), {"\"offset_m\" must be a number"}},
        {with("scale_std", -0.1), {"\"scale_std\"", "0 to 1"}},
        {with("offset_std_m", -0.1), {"\"offset_std_m\""}},
        {with("points", 3.5), {"\"points\"", "whole number"}},
        {with("points", -1), {"\"points\""}},
        {with("date", 20261215), {"\"date\" must be a string"}},
        {with("server", nlohmann::json::object()), {"\"server\" must be a string"}},
        {with("config", "default"), {"\"config\"", "JSON object"}},
    };
    for (const Case &c : cases) {
        const std::string error = errorOf(c.json);
        for (const auto &w : c.words)
            EXPECT_NE(error.find(w), std::string::npos) << "error \"" << error << "\" lacks \"" << w << "\"";
    }
}

TEST(RangeCalibration, BadTextIsRefusedWithTheParsersSentence)
{
    RangeCalibration out;
    std::string error;
    EXPECT_FALSE(rangeCalibrationFromText("{\"scale\": 1e400}", out, error));
    EXPECT_NE(error.find("range calibration"), std::string::npos) << error;
    EXPECT_FALSE(rangeCalibrationFromText("not json", out, error));
    EXPECT_FALSE(error.empty());
    // NaN cannot be written as JSON; infinities and huge numbers are refused by the limits.
    nlohmann::json j = toJson(sample());
    j["scale"] = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(rangeCalibrationFromJson(j, out, error));
}

TEST(RangeCalibration, ProfileOnTheCalibratedAxisPutsAPeakAtItsTrueRange)
{
    // A peak at measured bin 40 (binM 0.1: 4.0 m measured) is at true (4.0 - 0.05) / 1.02 m.
    std::vector<float> db(128, -80.0f);
    db[40] = 0.0f;
    const RangeCalibration c = sample();
    std::vector<float> out;
    double outBinM = 0;
    calibrateProfile(db, 0.1, c, out, outBinM);
    ASSERT_EQ(out.size(), db.size());
    EXPECT_DOUBLE_EQ(outBinM, 0.1 / 1.02);
    // Shift of 0.5 bins: the peak's power is split between output bins 39 and 40... read where
    // the output bin's measured range is 40 +- 0.5 bins.
    const auto peak = std::max_element(out.begin(), out.end()) - out.begin();
    const double trueM = (4.0 - 0.05) / 1.02;
    EXPECT_NEAR(static_cast<double>(peak) * outBinM, trueM, outBinM);
    // Output bin j samples measured bin j + 0.5: half the power of bin 40 at j = 39 and 40.
    EXPECT_NEAR(out[39], 10 * std::log10(0.5 + 0.5e-8), 1e-4);
    EXPECT_NEAR(out[40], 10 * std::log10(0.5 + 0.5e-8), 1e-4);
    // The last bin's measured range lies past the profile: nothing there.
    EXPECT_EQ(out.back(), -200.0f);
    // The identity calibration leaves the profile as it is.
    calibrateProfile(db, 0.1, RangeCalibration{}, out, outBinM);
    EXPECT_EQ(out, db);
    EXPECT_DOUBLE_EQ(outBinM, 0.1);
}

TEST(RangeCalibration, SummaryNamesBothTermsInTheCLocale)
{
    const std::string s = sample().summary();
    EXPECT_NE(s.find("scale 1.02000"), std::string::npos) << s;
    EXPECT_NE(s.find("offset 0.0500"), std::string::npos) << s;
}

TEST(RangeCalibration, FromARangeReportOnlyWithAUsableFit)
{
    nlohmann::json report = {{"procedure", "range"}, {"server", "IGEP,sim"}, {"config", {{"adc", {{"samples", 288}}}}},
                             {"fit", {{"scale", 1.003}, {"offset_m", -0.012}, {"scale_std", 0.0002}, {"offset_std_m", 0.001}, {"n", 420}}}};
    RangeCalibration c;
    std::string error;
    ASSERT_TRUE(rangeCalibrationFromReport(report, "2026-12-15T10:00:00Z", c, error)) << error;
    EXPECT_DOUBLE_EQ(c.scale, 1.003);
    EXPECT_DOUBLE_EQ(c.offsetM, -0.012);
    EXPECT_DOUBLE_EQ(c.scaleStd, 0.0002);
    EXPECT_DOUBLE_EQ(c.offsetStdM, 0.001);
    EXPECT_EQ(c.points, 420);
    EXPECT_EQ(c.server, "IGEP,sim");
    EXPECT_EQ(c.date, "2026-12-15T10:00:00Z");
    EXPECT_EQ(c.config, report["config"]);
    nlohmann::json noFit = report;
    noFit["fit"] = nullptr;
    EXPECT_FALSE(rangeCalibrationFromReport(noFit, "d", c, error));
    EXPECT_NE(error.find("no calibration fit"), std::string::npos) << error;
    nlohmann::json beam = report;
    beam["procedure"] = "beam";
    EXPECT_FALSE(rangeCalibrationFromReport(beam, "d", c, error));
    EXPECT_NE(error.find("\"beam\""), std::string::npos) << error;
    nlohmann::json wild = report;
    wild["fit"]["scale"] = 7.0;
    EXPECT_FALSE(rangeCalibrationFromReport(wild, "d", c, error));
    EXPECT_NE(error.find("\"scale\""), std::string::npos) << error;
    EXPECT_DOUBLE_EQ(c.scale, 1.003) << "a refused report changes nothing";
}

TEST(RangeCalibration, MismatchNamesTheRangeKeysThatDifferAndNotTheDetectors)
{
    RangeCalibration c = sample();
    c.config = {{"config_id", 3}, {"slope", 100}, {"samples", 1024}, {"window", "hann"}, {"threshold_db", 12.0}};
    EXPECT_TRUE(rangeCalibrationMismatch(c, c.config).empty());
    nlohmann::json now = c.config;
    now["config_id"] = 9;        // another id of the same configuration
    now["threshold_db"] = 20.0;  // detection only
    EXPECT_TRUE(rangeCalibrationMismatch(c, now).empty());
    now["slope"] = 120;
    now["samples"] = 2048;
    EXPECT_EQ(rangeCalibrationMismatch(c, now), (std::vector<std::string>{"samples", "slope"}));
    now["samples"] = 1024.0; // the same number written as a float
    EXPECT_EQ(rangeCalibrationMismatch(c, now), (std::vector<std::string>{"slope"}));
    c.config = nlohmann::json::object(); // a calibration that names no configuration
    EXPECT_TRUE(rangeCalibrationMismatch(c, now).empty());
}
