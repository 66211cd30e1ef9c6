// configCommands(): every intermediate configuration the server sees stays valid, end to end.
#include "configcommands.h"
#include "testserver.h"

#include "configjson.h"
#include "validation.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <random>

using namespace radar;
using namespace radar::test;

namespace {

RadarConfig randomValidConfig(std::mt19937 &rng)
{
    while (true) {
        RadarConfig c;
        auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
        c.dds.pattern = pick(0, 1) ? SweepPattern::Triangle : SweepPattern::Saw;
        c.dds.nincr = pick(64, 4095);
        c.dds.slope = pick(1, 1023);
        c.dds.bandwidthHz = pick(20, 250) * 1.0e6;
        c.dds.fstart = ConfigLimits::fstartMin() + pick(0, 4000);
        c.adc.divider = 1 << pick(0, 9);
        c.adc.samples = pick(16, 16384 / c.adc.divider);
        c.processing.window = static_cast<WindowKind>(pick(0, 3));
        c.processing.padding = pick(1, 4);
        c.detector.mode = static_cast<DetectorMode>(pick(0, 2));
        c.detector.thresholdDb = -pick(10, 90);
        if (validate(c).empty())
            return c;
    }
}

} // namespace

TEST(ConfigCommands, NothingWhenEqualOrTargetInvalid)
{
    EXPECT_TRUE(client::configCommands(RadarConfig{}, RadarConfig{}).empty());
    RadarConfig bad;
    bad.adc.samples = 99999;
    EXPECT_TRUE(client::configCommands(RadarConfig{}, bad).empty());
}

TEST(ConfigCommands, OrderThatTheServerAcceptsStepByStep)
{
    TestServer s;
    auto c = s.connect();
    std::mt19937 rng(77);
    RadarConfig current;
    for (int round = 0; round < 40; ++round) {
        RadarConfig next = randomValidConfig(rng);
        if (round % 5 == 0) {
            // The hard case: many more samples at a smaller divider, and the reverse.
            next.adc.divider = current.adc.divider > 1 ? 1 : 8;
            next.adc.samples = 16384 / next.adc.divider;
        }
        for (const std::string &cmd : client::configCommands(current, next)) {
            std::string error;
            ASSERT_TRUE(c.command(cmd, error)) << "round " << round << ": " << cmd << " -> " << error;
        }
        std::string answer, error;
        ASSERT_TRUE(c.query("CONF:ALL?", answer, error)) << error;
        auto j = nlohmann::json::parse(answer);
        j.erase("config_id");
        EXPECT_EQ(j, toJson(next)) << "round " << round;
        current = next;
    }
}
