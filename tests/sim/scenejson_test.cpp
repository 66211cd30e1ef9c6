// Hostile scene text (SIMulation:SCENe blocks, scene files): numbers beyond a double, integers
// beyond 64 bits, deep nesting, wrong types and huge strings are refused with one short message
// naming the JSON path, and never throw or overflow the stack.

#include "scene.h"

#include "../core/localeguard.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

using namespace radar::sim;

namespace {

const std::string kHead = R"({"format": "radar-scene/1", "name": "t")";

std::string refuseText(const std::string &text)
{
    Scene out;
    out.name = "untouched";
    std::string error;
    EXPECT_FALSE(parseSceneText(text, out, error)) << text.substr(0, 80);
    EXPECT_EQ(out.name, "untouched");
    EXPECT_LT(error.size(), 600u) << "messages stay short whatever the input";
    return error;
}

std::string startsWith(const std::string &text, const std::string &start)
{
    return text.rfind(start, 0) == 0 ? std::string() : "\"" + text + "\" does not start with \"" + start + "\"";
}

std::string deep(std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

} // namespace

TEST(SceneJson, NumbersBeyondADoubleNameTheirPath)
{
    EXPECT_EQ(startsWith(refuseText(kHead + R"(, "seed": 1e400})"), "seed: the number 1e400"), "");
    EXPECT_EQ(startsWith(refuseText(kHead + R"(, "seed": -1e400})"), "seed: the number -1e400"), "");
    EXPECT_EQ(startsWith(refuseText(kHead + R"(, "walls": [{"from": [0, 0], "to": [1, 1e999]}]})"),
                         "walls[0].to[1]: the number 1e999"),
              "");
}

TEST(SceneJson, IntegersBeyond64BitsAreRefusedNotWrapped)
{
    EXPECT_EQ(startsWith(refuseText(kHead + R"(, "seed": 18446744073709551616})"),
                         "seed: expected a non-negative integer, got number 1.8446744073709552e+19"),
              "");
    EXPECT_EQ(startsWith(refuseText(kHead + R"(, "seed": -1})"), "seed: expected a non-negative integer"), "");
    Scene s;
    std::string error;
    ASSERT_TRUE(parseSceneText(kHead + R"(, "seed": 18446744073709551615})", s, error)) << error;
    EXPECT_EQ(s.seed, 18446744073709551615ULL);
}

TEST(SceneJson, DeepNestingIsRefusedBeforeItExists)
{
    EXPECT_EQ(startsWith(refuseText(kHead + R"(, "walls": )" + deep(150000) + "}"), "walls[0][0][0]"), "");
    std::string objects;
    for (int i = 0; i < 150000; ++i)
        objects += R"({"sensor":)";
    objects += "1" + std::string(150000, '}');
    const std::string error = refuseText(objects);
    EXPECT_NE(error.find("nested deeper than 64"), std::string::npos) << error;
    // Within the limit, a deep value where none belongs is a type error with a short description.
    EXPECT_EQ(startsWith(refuseText(kHead + R"(, "seed": )" + deep(60) + "}"), "seed: expected a non-negative integer, got array [[[["),
              "");
}

TEST(SceneJson, WrongTypesAndHugeStringsGiveShortMessages)
{
    EXPECT_EQ(startsWith(refuseText(kHead + R"(, "seed": "3"})"), "seed: expected a non-negative integer, got string \"3\""), "");
    const std::string huge(1 << 20, 'x');
    EXPECT_EQ(startsWith(refuseText(R"({"format": "radar-scene/1", "name": ")" + huge + "\"}"), "name: must have 1 to 200"), "");
    EXPECT_EQ(startsWith(refuseText(kHead + R"(, "walls": [{"from": [0, 0], "to": [1, 0], "material": ")" + huge + "\"}]}"),
                         "walls[0].material: unknown material"),
              "");
    EXPECT_EQ(startsWith(refuseText(kHead + ", \"" + huge + "\": 1}"), "xxxxxxxx"), "");
    EXPECT_NE(refuseText(kHead + ", \"sensor\": \"" + huge).find("sensor: not valid JSON"), std::string::npos);
}

TEST(SceneJson, AHostileSceneFileIsRefusedWithItsName)
{
    const std::string path = std::string(RADAR_BINARY_DIR) + "/sim-hostile-scene.json";
    std::ofstream(path) << kHead << R"(, "seed": 1e400})";
    Scene out;
    std::string error;
    EXPECT_FALSE(loadSceneFile(path, out, error));
    EXPECT_EQ(startsWith(error, path + ": seed: the number 1e400"), "");
    std::filesystem::remove(path);
}

TEST(SceneJson, NumbersReadTheSameUnderACzechLocale)
{
    radar::test::CzechLocale czech;
    ASSERT_TRUE(czech.active()) << "cs_CZ.UTF-8 is not installed (scripts/install-deps.sh generates it)";
    Scene s;
    std::string error;
    ASSERT_TRUE(parseSceneText(kHead + R"(, "reflectors": [{"position": [12.5, 0.25, 1.5], "rcs_dbsm": 3.5}]})", s, error)) << error;
    ASSERT_EQ(s.reflectors.size(), 1u);
    EXPECT_EQ(s.reflectors[0].position[0], 12.5);
    EXPECT_EQ(s.reflectors[0].position[1], 0.25);
    // Messages print numbers with a decimal point too (they are read by programs and tests).
    const std::string bad = refuseText(kHead + R"(, "sensor": {"azimuth_hpbw_deg": 0.5}})");
    EXPECT_EQ(startsWith(bad, "sensor.azimuth_hpbw_deg: 0.5 is out of range"), "");
}
