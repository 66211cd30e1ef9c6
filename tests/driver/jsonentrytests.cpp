// The server's JSON entry points (CONFigure:ALL, SIMulation:SCENe) under hostile JSON, and its
// JSON and number answers under a Czech locale: refused with -224 or -222 naming what is wrong,
// nothing changes, the server keeps answering.
#include "configcommands.h"
#include "testserver.h"

#include "../core/localeguard.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <regex>

using namespace radar;
using namespace radar::test;

namespace {

std::string block(const std::string &payload)
{
    const std::string length = std::to_string(payload.size());
    return "#" + std::to_string(length.size()) + length + payload;
}

std::string deep(std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

// The command's error, or "" when it was accepted.
std::string refusal(client::SyncClient &c, const std::string &line)
{
    std::string error;
    return c.command(line, error) ? std::string() : error;
}

bool hasDecimalComma(const std::string &text) { return std::regex_search(text, std::regex("[0-9],[0-9]")); }

} // namespace

TEST(JsonEntry, ConfAllRefusesJsonTheParserCannotHold)
{
    TestServer s;
    auto c = s.connect();
    const std::string before = q(c, "CONF:ALL?");
    const struct {
        std::string json;
        int code;
        std::string shown;
    } cases[] = {
        {R"({"samples": 1e400})", -224, "samples: the number 1e400"},
        {R"({"threshold_db": -1e400})", -224, "threshold_db: the number -1e400"},
        {R"({"samples": 4294967584})", -222, "samples: 4294967584 is not valid"},
        {R"({"samples": 1e10})", -222, "samples: 10000000000.0 is not valid"},
        {R"({"samples": 18446744073709551616})", -222, "samples: 1.8446744073709552e+19 is not valid"},
        {R"({"samples": 18446744073709551615})", -222, "samples: 18446744073709551615 is not valid"},
        // Within the 64 KiB a command may have: deep enough that dump() overflowed the stack.
        {R"({"samples": )" + deep(32000) + "}", -224, "samples[0][0]"},
        {R"({"pattern": ")" + std::string(60000, 'S') + "\"}", -104, "pattern: \"\"SSSS"}, // quotes doubled in the answer
        {R"({"samples": 512)", -224, "CONF:ALL: not valid JSON"},
    };
    for (const auto &k : cases) {
        const std::string error = refusal(c, "CONF:ALL " + block(k.json));
        EXPECT_EQ(errorCode(error), k.code) << error.substr(0, 200);
        EXPECT_NE(error.find(k.shown), std::string::npos) << error.substr(0, 200);
        EXPECT_LT(error.size(), 400u);
        EXPECT_EQ(q(c, "CONF:ALL?"), before) << "a refused change changes nothing";
    }
}

TEST(JsonEntry, SimSceneRefusesHostileJsonAndKeepsServing)
{
    server::ServerOptions o;
    o.backend = "sim";
    o.fast = true;
    TestServer s(o);
    auto c = s.connect();
    const std::string scene = q(c, "SIM:SCEN?");
    const std::string head = R"({"format": "radar-scene/1", "name": "hostile")";
    const struct {
        std::string json;
        std::string shown;
    } cases[] = {
        {head + R"(, "seed": 1e400})", "seed: the number 1e400"},
        {head + R"(, "seed": -1e400})", "seed: the number -1e400"},
        {head + R"(, "seed": 18446744073709551616})", "seed: expected a non-negative integer"},
        {head + R"(, "walls": )" + deep(150000) + "}", "walls[0][0]"},
        {head + R"(, "seed": "3"})", "seed: expected a non-negative integer, got string"},
        {head + R"(, "walls": [{"from": [0, 0], "to": [1, 0], "material": ")" + std::string(1 << 20, 'm') + "\"}]}",
         "walls[0].material: unknown material"},
    };
    for (const auto &k : cases) {
        const std::string error = refusal(c, "SIM:SCEN " + block(k.json));
        EXPECT_EQ(errorCode(error), -224) << error.substr(0, 200);
        EXPECT_NE(error.find(k.shown), std::string::npos) << error.substr(0, 200);
        EXPECT_LT(error.size(), 600u);
        EXPECT_EQ(q(c, "SIM:SCEN?"), scene) << "a refused scene changes nothing";
    }
    EXPECT_EQ(q(c, "*IDN?").empty(), false);
}

TEST(JsonEntry, AnswersUseADecimalPointUnderACzechLocale)
{
    CzechLocale czech;
    ASSERT_TRUE(czech.active()) << "cs_CZ.UTF-8 is not installed (scripts/install-deps.sh generates it)";
    TestServer s;
    auto c = s.connect();
    cmd(c, "CONF:ADC:SAMP 240"); // 2.48 ramps: CONF:DER? carries a warning with a number
    const std::string derived = q(c, "CONF:DER?");
    EXPECT_FALSE(hasDecimalComma(derived)) << derived;
    EXPECT_NE(derived.find("2.48 ramps"), std::string::npos) << derived;
    const std::string targets = q(c, "MEAS:TARG?");
    const auto j = nlohmann::json::parse(targets, nullptr, false);
    ASSERT_FALSE(j.is_discarded()) << "MEAS:TARG? is not JSON: " << targets;
    ASSERT_FALSE(j["targets"].empty()) << targets;
    EXPECT_GT(j["targets"][0]["range_m"].get<double>(), 0.5) << targets;
    const std::string error = refusal(c, "CONF:ALL '{\"pfa\": 0.75}'");
    EXPECT_NE(error.find("0.75"), std::string::npos) << error;
    EXPECT_FALSE(hasDecimalComma(error)) << error;
    cmd(c, "CONF:DET:THR -42.5");
    EXPECT_EQ(q(c, "CONF:DET:THR?"), "-42.5");
    const std::string all = q(c, "CONF:ALL?");
    EXPECT_NE(all.find("\"threshold_db\":-42.5"), std::string::npos) << all;
}

TEST(JsonEntry, ConfigCommandsUseADecimalPointUnderACzechLocale)
{
    CzechLocale czech;
    ASSERT_TRUE(czech.active());
    RadarConfig to;
    to.detector.thresholdDb = -42.5;
    to.detector.falseAlarmProbability = 0.0025;
    bool sawThreshold = false;
    for (const std::string &command : client::configCommands(RadarConfig{}, to)) {
        EXPECT_FALSE(hasDecimalComma(command)) << command;
        sawThreshold = sawThreshold || command.find("-42.5") != std::string::npos;
    }
    EXPECT_TRUE(sawThreshold);
}
