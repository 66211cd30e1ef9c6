// CONFigure:ALL? and CONFigure:DERived? with a config_id (extension): the configuration a frame
// was taken with, even after the radar moved on, so that a recorder never has to drop the frame.
#include "testserver.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

using namespace radar;
using namespace radar::test;

TEST(ConfigHistory, AnEarlierConfigIdAnswersTheConfigurationItHad)
{
    TestServer server;
    auto c = server.connect();
    const auto first = nlohmann::json::parse(q(c, "CONF:ALL?"));
    const auto firstDerived = nlohmann::json::parse(q(c, "CONF:DER?"));
    const unsigned firstId = first["config_id"];
    cmd(c, "CONF:DDS:BWID 125e6");
    cmd(c, "CONF:ADC:SAMP 144");
    const auto now = nlohmann::json::parse(q(c, "CONF:ALL?"));
    ASSERT_EQ(now["config_id"].get<unsigned>(), firstId + 2);

    const auto old = nlohmann::json::parse(q(c, "CONF:ALL? " + std::to_string(firstId)));
    EXPECT_EQ(old, first);
    EXPECT_EQ(nlohmann::json::parse(q(c, "CONF:DER? " + std::to_string(firstId))), firstDerived);
    const auto middle = nlohmann::json::parse(q(c, "CONF:ALL? " + std::to_string(firstId + 1)));
    EXPECT_EQ(middle["samples"], first["samples"]);
    EXPECT_NE(middle["bandwidth_hz"], first["bandwidth_hz"]);
    EXPECT_EQ(nlohmann::json::parse(q(c, "CONF:ALL? " + std::to_string(firstId + 2))), now);
    // The derived values follow the configuration asked for: half the bandwidth, twice the bin.
    const auto derivedMiddle = nlohmann::json::parse(q(c, "CONF:DER? " + std::to_string(firstId + 1)));
    EXPECT_NEAR(derivedMiddle["bin_m"].get<double>(), 2 * firstDerived["bin_m"].get<double>(), 1e-9);
}

TEST(ConfigHistory, AnIdNotHeldIsRefusedNamingWhatIsHeld)
{
    TestServer server;
    auto c = server.connect();
    const unsigned id = nlohmann::json::parse(q(c, "CONF:ALL?"))["config_id"];
    for (const std::string &bad : {std::to_string(id + 1), std::string("4294967297"), std::string("-1"), std::string("HANN")}) {
        std::string answer, error;
        EXPECT_FALSE(c.query("CONF:ALL? " + bad, answer, error)) << bad;
        EXPECT_NE(errorCode(error), 0) << bad << ": " << error;
        EXPECT_TRUE(answer.empty()) << bad;
    }
    std::string answer, error;
    EXPECT_FALSE(c.query("CONF:DER? " + std::to_string(id + 5), answer, error));
    EXPECT_EQ(errorCode(error), -222) << error;
    EXPECT_NE(error.find("not held"), std::string::npos) << error;
    EXPECT_EQ(q(c, "*IDN?").empty(), false); // the connection is still in step
}

TEST(ConfigHistory, TheOldestIdsLeaveTheHistoryFirst)
{
    TestServer server;
    auto c = server.connect();
    const unsigned first = nlohmann::json::parse(q(c, "CONF:ALL?"))["config_id"];
    for (int i = 0; i < 70; ++i)
        cmd(c, std::string("CONF:PROC:PAD ") + (i % 2 ? "1" : "2"));
    std::string answer, error;
    EXPECT_FALSE(c.query("CONF:ALL? " + std::to_string(first), answer, error)); // 70 changes ago
    EXPECT_EQ(errorCode(error), -222) << error;
    EXPECT_EQ(nlohmann::json::parse(q(c, "CONF:ALL? " + std::to_string(first + 70 - 64)))["config_id"].get<unsigned>(),
              first + 70 - 64);
}
