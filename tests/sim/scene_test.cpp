// Scene parsing: the contract's scenes load, every kind of bad input is refused with the JSON
// path and what is allowed, and a refused scene leaves the output untouched.

#include "scene.h"
#include "simtestsupport.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

using namespace radar::sim;
using nlohmann::json;

namespace {

json minimal()
{
    return json{{"format", "radar-scene/1"}, {"name", "t"}};
}

// Parses `j`, expects failure, returns the error; checks that `out` is left alone.
std::string refuse(const json &j)
{
    Scene out;
    out.name = "untouched";
    out.walls.push_back({});
    std::string error;
    EXPECT_FALSE(parseScene(j, out, error)) << j.dump();
    EXPECT_EQ(out.name, "untouched");
    EXPECT_EQ(out.walls.size(), 1u);
    return error;
}

} // namespace

TEST(SceneParse, ProjectScenesLoad)
{
    int count = 0;
    for (const auto &entry : std::filesystem::directory_iterator(std::string(RADAR_SOURCE_DIR) + "/resources/scenes")) {
        if (entry.path().extension() != ".json")
            continue;
        Scene s;
        std::string error;
        EXPECT_TRUE(loadSceneFile(entry.path().string(), s, error)) << entry.path() << ": " << error;
        EXPECT_FALSE(s.name.empty()) << entry.path();
        ++count;
    }
    // The scenes the tests, the docs and the programs' defaults use all ship with the project.
    EXPECT_GE(count, 8);
}

TEST(SceneParse, EntranceHallFields)
{
    Scene s;
    std::string error;
    ASSERT_TRUE(loadSceneFile(test::projectScene("entrance-hall.json"), s, error)) << error;
    EXPECT_EQ(s.name, "entrance-hall");
    EXPECT_EQ(s.seed, 3u);
    EXPECT_EQ(s.walls.size(), 9u);
    EXPECT_EQ(s.walls[3].material, "glass");
    EXPECT_DOUBLE_EQ(s.walls[3].height[1], 2.5);
    EXPECT_EQ(s.polygons.size(), 4u);
    EXPECT_EQ(s.polygons[0].points.size(), 4u);
    ASSERT_EQ(s.movers.size(), 1u);
    EXPECT_DOUBLE_EQ(s.movers[0].speedMps, 4.0);
    EXPECT_TRUE(s.movers[0].loop);
    ASSERT_TRUE(s.trajectory.has_value());
    EXPECT_DOUBLE_EQ(s.trajectory->mountDeg, 90.0);
    EXPECT_EQ(s.trajectory->waypoints.size(), 6u);
    EXPECT_DOUBLE_EQ(s.trajectory->waypoints[4].headingDeg, 540.0);
    EXPECT_DOUBLE_EQ(s.sensor.position[2], 1.0);
    EXPECT_DOUBLE_EQ(s.sensor.azimuthHpbwDeg, 26.0); // default
    EXPECT_TRUE(s.sensor.lambdaElevation);
}

TEST(SceneParse, ContractExampleWithCustomMaterialAndSweeper)
{
    const json j = json::parse(R"({
      "format": "radar-scene/1", "name": "example", "seed": 1,
      "sensor": {"position": [0, 0, 1.3], "heading_deg": 0, "azimuth_hpbw_deg": 20,
                 "elevation_pattern": 25.0, "noise_floor_db": -80},
      "walls": [{"from": [4, -3], "to": [4, 3], "material": "painted-steel", "height": [0, 3]}],
      "materials": {"painted-steel": {"transmittance_db": -9.0, "reflectivity_db": -0.5,
                                      "visibility_deg": 20.0, "diffuse_db": -12.0},
                    "brick": {"diffuse_db": -30}},
      "sample": {"distance_m": 2.5},
      "trajectory": {"mount_deg": 90, "waypoints": [{"t": 0, "x": 0, "y": 0, "heading_deg": 90}],
                     "sweeper": {"amplitude_deg": 70, "period_s": 6}}
    })");
    Scene s;
    std::string error;
    ASSERT_TRUE(parseScene(j, s, error)) << error;
    EXPECT_FALSE(s.sensor.lambdaElevation);
    EXPECT_DOUBLE_EQ(s.sensor.elevationHpbwDeg, 25.0);
    EXPECT_DOUBLE_EQ(s.sensor.noiseFloorDb, -80.0);
    EXPECT_DOUBLE_EQ(s.materials.at("painted-steel").transmittanceDb, -9.0);
    // An override keeps the built-in values it does not name.
    EXPECT_DOUBLE_EQ(s.materials.at("brick").diffuseDb, -30.0);
    EXPECT_DOUBLE_EQ(s.materials.at("brick").transmittanceDb, builtinMaterials().at("brick").transmittanceDb);
    EXPECT_DOUBLE_EQ(s.sampleDistanceM, 2.5);
    ASSERT_TRUE(s.trajectory->sweeper.has_value());
    EXPECT_DOUBLE_EQ((*s.trajectory->sweeper)[1], 6.0);
}

TEST(SceneParse, BuiltinTableIsTheThesisTable)
{
    const auto &m = builtinMaterials();
    ASSERT_EQ(m.size(), 9u);
    EXPECT_DOUBLE_EQ(m.at("brick").transmittanceDb, -8.347);
    EXPECT_DOUBLE_EQ(m.at("glass").reflectivityDb, -2.768);
    EXPECT_DOUBLE_EQ(m.at("glass").visibilityDeg, 18.0);
    EXPECT_DOUBLE_EQ(m.at("aluminium").diffuseDb, -35.0);
}

TEST(SceneParse, UnknownMaterialNamesPathAndKnownOnes)
{
    json j = minimal();
    j["walls"] = json::array();
    for (int i = 0; i < 3; ++i)
        j["walls"].push_back({{"from", {0, 0}}, {"to", {1, 0}}, {"material", "brick"}});
    j["walls"].push_back({{"from", {0, 0}}, {"to", {1, 0}}, {"material", "brik"}});
    j["materials"] = {{"steel", {{"transmittance_db", -20}, {"reflectivity_db", 0}}}};
    const std::string e = refuse(j);
    EXPECT_NE(e.find("walls[3].material: unknown material \"brik\"; known: "), std::string::npos) << e;
    EXPECT_NE(e.find("paper"), std::string::npos) << e;
    EXPECT_NE(e.find("brick"), std::string::npos) << e;
    EXPECT_NE(e.find("steel"), std::string::npos) << e;
    EXPECT_NE(e.find("or one defined under \"materials\""), std::string::npos) << e;
}

struct BadCase {
    const char *patch; // JSON merged into the minimal scene
    const char *path;  // expected at the start of the message
    const char *hint;  // expected somewhere in it
};

class SceneRefusal : public ::testing::TestWithParam<BadCase> {};

TEST_P(SceneRefusal, NamesPathAndAllowed)
{
    json j = minimal();
    j.merge_patch(json::parse(GetParam().patch));
    const std::string e = refuse(j);
    EXPECT_EQ(e.rfind(GetParam().path, 0), 0u) << e;
    EXPECT_NE(e.find(GetParam().hint), std::string::npos) << e;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SceneRefusal,
    ::testing::Values(
        BadCase{R"({"format": "radar-scene/2"})", "format:", "allowed: \"radar-scene/1\""},
        BadCase{R"({"name": 5})", "name:", "expected a string"},
        BadCase{R"({"name": ""})", "name:", "1 to 200"},
        BadCase{R"({"seed": -1})", "seed:", "non-negative integer"},
        BadCase{R"({"seed": 1.5})", "seed:", "non-negative integer"},
        BadCase{R"({"refelctors": []})", "refelctors:", "allowed here: format, name"},
        BadCase{R"({"sensor": {"position": [0, 0]}})", "sensor.position:", "allowed: 3"},
        BadCase{R"({"sensor": {"azimuth_hpbw_deg": 0}})", "sensor.azimuth_hpbw_deg:", "allowed: a number in [1, 120]"},
        BadCase{R"({"sensor": {"elevation_pattern": "lamda"}})", "sensor.elevation_pattern:", "\"lambda\""},
        BadCase{R"({"sensor": {"heading": 3}})", "sensor.heading:", "heading_deg"},
        BadCase{R"({"walls": {}})", "walls:", "expected an array"},
        BadCase{R"({"walls": [{"from": [0, 0], "to": [0, 0], "material": "brick"}]})", "walls[0].to:", "1 mm"},
        BadCase{R"({"walls": [{"from": [0, 0], "to": [1, 0], "material": "brick", "height": [2, 1]}]})", "walls[0].height:", "top > bottom"},
        BadCase{R"({"walls": [{"from": [0, "a"], "to": [1, 0], "material": "brick"}]})", "walls[0].from[1]:", "expected a number"},
        BadCase{R"({"walls": [{"to": [1, 0], "material": "brick"}]})", "walls[0].from:", "missing"},
        BadCase{R"({"polygons": [{"points": [[0, 0], [1, 0]], "material": "brick"}]})", "polygons[0].points:", "allowed: 3 to 200"},
        BadCase{R"({"reflectors": [{"position": [1, 0, 1], "rcs_dbsm": 100}]})", "reflectors[0].rcs_dbsm:", "[-60, 60]"},
        BadCase{R"({"movers": [{"path": [[0, 0], [1, 0]], "speed_mps": -1}]})", "movers[0].speed_mps:", "[0, 100]"},
        BadCase{R"({"movers": [{"path": [[0, 0], [1, 0]], "loop": "yes"}]})", "movers[0].loop:", "true or false"},
        BadCase{R"({"materials": {"x": {"reflectivity_db": -1}}})", "materials.x.transmittance_db:", "missing"},
        BadCase{R"({"materials": {"x": {"transmittance_db": 3, "reflectivity_db": -1}}})", "materials.x.transmittance_db:", "[-200, 0]"},
        BadCase{R"({"sample": {"distance_m": 0}})", "sample.distance_m:", "[0.1, 100]"},
        BadCase{R"({"trajectory": {"waypoints": []}})", "trajectory.waypoints:", "allowed: 1 to 100000"},
        BadCase{R"({"trajectory": {"waypoints": [{"t": 1, "x": 0, "y": 0}, {"t": 1, "x": 1, "y": 0}]}})", "trajectory.waypoints[1].t:", "increase"},
        BadCase{R"({"trajectory": {"waypoints": [{"t": 0, "x": 0, "y": 0}], "sweeper": {"amplitude_deg": 10, "period_s": 0}}})",
                "trajectory.sweeper.period_s:", "(0, 1e+06]"}));

TEST(SceneParse, SizeLimits)
{
    json j = minimal();
    j["reflectors"] = json::array();
    for (int i = 0; i < 1001; ++i)
        j["reflectors"].push_back({{"position", {1.0 + i, 0.0, 1.0}}});
    std::string e = refuse(j);
    EXPECT_EQ(e.rfind("reflectors: has 1001 elements; allowed: 0 to 1000", 0), 0u) << e;
    json k = minimal();
    k["polygons"] = json::array();
    json pentagon = {{"points", {{0, 0}, {1, 0}, {1, 1}, {0.5, 1.5}, {0, 1}}}, {"material", "brick"}};
    for (int i = 0; i < 900; ++i) // 4500 edges
        k["polygons"].push_back(pentagon);
    e = refuse(k);
    EXPECT_NE(e.find("surfaces"), std::string::npos) << e;
}

TEST(SceneParse, MissingFormatAndName)
{
    std::string e = refuse(json{{"name", "x"}});
    EXPECT_EQ(e.rfind("format: missing", 0), 0u) << e;
    e = refuse(json{{"format", "radar-scene/1"}});
    EXPECT_EQ(e.rfind("name: missing", 0), 0u) << e;
    e = refuse(json::array());
    EXPECT_NE(e.find("expected an object"), std::string::npos) << e;
}

TEST(SceneParse, JsonSyntaxErrorIsReported)
{
    Scene out;
    out.name = "untouched";
    std::string error;
    EXPECT_FALSE(parseSceneText("{\"format\": \"radar-scene/1\", \"name\": ", out, error));
    EXPECT_NE(error.find("not valid JSON"), std::string::npos) << error;
    EXPECT_EQ(out.name, "untouched");
}

TEST(SceneParse, FileErrorsNameTheFile)
{
    Scene out;
    out.name = "untouched";
    std::string error;
    EXPECT_FALSE(loadSceneFile("/nonexistent/scene.json", out, error));
    EXPECT_NE(error.find("/nonexistent/scene.json"), std::string::npos) << error;
    EXPECT_NE(error.find("cannot open"), std::string::npos) << error;

    EXPECT_FALSE(loadSceneFile(RADAR_BINARY_DIR, out, error));
    EXPECT_NE(error.find("is a directory"), std::string::npos) << error;

    const std::string path = std::string(RADAR_BINARY_DIR) + "/sim-bad-scene.json";
    std::ofstream(path) << R"({"format": "radar-scene/1", "name": "x", "walls": [{"from": [0,0], "to": [1,0], "material": "brik"}]})";
    EXPECT_FALSE(loadSceneFile(path, out, error));
    EXPECT_EQ(error.rfind(path + ": walls[0].material: unknown material \"brik\"", 0), 0u) << error;
    EXPECT_EQ(out.name, "untouched");
    std::filesystem::remove(path);
}
