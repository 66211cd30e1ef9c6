#include "mappingparams.h"

#include "../core/localeguard.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>

using namespace radar::mapping;

TEST(MappingParams, DefaultsAreTheThesisValues)
{
    const MappingParams p;
    EXPECT_DOUBLE_EQ(p.beamWidthDeg, 26.0);        // 4.4.1
    EXPECT_DOUBLE_EQ(p.cosExponent, 10.0);         // eq. 5.5
    EXPECT_DOUBLE_EQ(p.occupiedHitOffset, 0.3);    // eq. 5.2
    EXPECT_DOUBLE_EQ(p.occupiedMissOffset, 0.1);
    EXPECT_DOUBLE_EQ(p.freeHitOffset, 0.15);       // eq. 5.3
    EXPECT_DOUBLE_EQ(p.freeMissOffset, 0.05);
    EXPECT_DOUBLE_EQ(p.directionBinDeg, 26.0);     // 6.2.2
    EXPECT_EQ(p.directionBins(), 14);              // ceil(360 / 26)
    EXPECT_DOUBLE_EQ(p.clampMin, 0.12);            // OctoMap
    EXPECT_DOUBLE_EQ(p.clampMax, 0.97);
    EXPECT_EQ(validate(p), "");
}

TEST(MappingParams, JsonOverridesOnlyTheKeysGiven)
{
    MappingParams p;
    std::string error;
    ASSERT_TRUE(paramsFromJson(nlohmann::json::parse(R"({"resolutionM": 0.1, "exactArc": true, "sharpenWidth": 5})"), p, error)) << error;
    EXPECT_DOUBLE_EQ(p.resolutionM, 0.1);
    EXPECT_TRUE(p.exactArc);
    EXPECT_EQ(p.sharpenWidth, 5);
    EXPECT_DOUBLE_EQ(p.thresholdDb, MappingParams{}.thresholdDb);
}

TEST(MappingParams, RoundTripsThroughJson)
{
    MappingParams p;
    p.rangeFalloff = 5.5;
    p.useNormals = false;
    MappingParams q;
    std::string error;
    ASSERT_TRUE(paramsFromJson(paramsToJson(p), q, error)) << error;
    EXPECT_DOUBLE_EQ(q.rangeFalloff, 5.5);
    EXPECT_FALSE(q.useNormals);
}

TEST(MappingParams, BadInputNamesTheKeyAndChangesNothing)
{
    const struct {
        const char *json;
        const char *mentions;
    } cases[] = {
        {R"({"resolutionM": "fine"})", "resolutionM"},
        {R"({"resolutionM": -1})", "resolutionM"},
        {R"({"tileCells": 2.5})", "tileCells"},
        {R"({"exactArc": 1})", "exactArc"},
        {R"({"directionBinDeg": 10})", "directionBinDeg"},
        {R"({"rangeMinM": 30})", "rangeMaxM"},
        {R"({"clampMax": 0.3})", "clampMax"},
        {R"({"thresold": 3})", "thresold"},
        {R"([1, 2])", "object"},
    };
    for (const auto &c : cases) {
        MappingParams p;
        p.thresholdDb = 7.25;
        std::string error;
        EXPECT_FALSE(paramsFromJson(nlohmann::json::parse(c.json), p, error)) << c.json;
        EXPECT_NE(error.find(c.mentions), std::string::npos) << error;
        EXPECT_DOUBLE_EQ(p.thresholdDb, 7.25);
        EXPECT_DOUBLE_EQ(p.resolutionM, 0.05);
    }
}

TEST(MappingParams, FileErrorsNameTheFile)
{
    MappingParams p;
    std::string error;
    EXPECT_FALSE(loadParamsFile("/nonexistent/params.json", p, error));
    EXPECT_NE(error.find("/nonexistent/params.json"), std::string::npos);
    const std::string path = std::string(RADAR_BINARY_DIR) + "/mapping-params-test.json";
    std::ofstream(path) << "{ \"resolutionM\": ";
    EXPECT_FALSE(loadParamsFile(path, p, error));
    EXPECT_NE(error.find("not valid JSON"), std::string::npos);
    std::ofstream(path) << R"({"resolutionM": 0.2})";
    EXPECT_TRUE(loadParamsFile(path, p, error)) << error;
    EXPECT_DOUBLE_EQ(p.resolutionM, 0.2);
    std::remove(path.c_str());
}

namespace {

// Writes `text` as a parameter file, expects it refused with a short message starting with the
// file's name and then `start`, and the parameters untouched.
void expectFileRefused(const std::string &text, const std::string &start)
{
    const std::string path = std::string(RADAR_BINARY_DIR) + "/mapping-params-hostile.json";
    std::ofstream(path, std::ios::binary) << text;
    MappingParams p;
    p.thresholdDb = 7.25;
    std::string error;
    EXPECT_FALSE(loadParamsFile(path, p, error)) << text.substr(0, 60);
    EXPECT_EQ(error.rfind(path + ": " + start, 0), 0u) << error.substr(0, 300);
    EXPECT_LT(error.size(), 1500u); // an unknown key lists the allowed ones, which grow with the parameters
    EXPECT_DOUBLE_EQ(p.thresholdDb, 7.25);
    std::remove(path.c_str());
}

} // namespace

TEST(MappingParams, HostileFilesAreRefusedWithThePath)
{
    expectFileRefused(R"({"resolutionM": 1e400})", "resolutionM: the number 1e400");
    expectFileRefused(R"({"tileCells": -1e400})", "tileCells: the number -1e400");
    // 2^64 - 1 read as long long is -1, which passed the +-1e6 check before.
    expectFileRefused(R"({"tileCells": 18446744073709551615})", "tileCells: 18446744073709551615 is out of range");
    expectFileRefused(R"({"tileCells": 18446744073709551616})", "tileCells: expected an integer, got 1.8446744073709552e+19");
    expectFileRefused(R"({"sharpenWidth": 1e10})", "sharpenWidth: expected an integer");
    expectFileRefused(R"({"exactArc": )" + std::string(150000, '[') + std::string(150000, ']') + "}", "exactArc[0][0]");
    expectFileRefused(R"({"exactArc": )" + std::string(60, '[') + std::string(60, ']') + "}", "exactArc: expected true or false, got [[[[");
    expectFileRefused(R"({"exactArc": ")" + std::string(1 << 20, 'y') + "\"}", "exactArc: expected true or false, got \"yyyy");
    expectFileRefused("{\"" + std::string(1 << 20, 'k') + "\": 1}", "kkkk");
}

TEST(MappingParams, MessagesUseADecimalPointUnderACzechLocale)
{
    radar::test::CzechLocale czech;
    ASSERT_TRUE(czech.active()) << "cs_CZ.UTF-8 is not installed (scripts/install-deps.sh generates it)";
    MappingParams p;
    p.resolutionM = 0.0025;
    EXPECT_EQ(validate(p), "resolutionM: 0.0025 is not allowed; allowed: 0.005 to 5 m");
    p = MappingParams{};
    std::string error;
    ASSERT_TRUE(paramsFromJson(nlohmann::json::parse(R"({"resolutionM": 0.125})"), p, error)) << error;
    EXPECT_EQ(p.resolutionM, 0.125);
}
