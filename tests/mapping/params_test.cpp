#include "mappingparams.h"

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
