#pragma once
// CONTRACT HEADER (written by the lead so driver/ can build against it; the simulator's author
// may add fields and functions but not change what is here).
//
// A simulation scene (docs/scene-format.md) as parsed, validated data.

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace radar::sim {

struct Material {
    double transmittanceDb = 0;  // two-way loss of what is seen through it
    double reflectivityDb = 0;   // echo at normal incidence relative to the reference reflector
    double visibilityDeg = 26;   // full incidence-angle width within 3 dB of normal incidence
    double diffuseDb = -15;      // floor of the echo at large incidence angles
};

struct Wall {
    std::array<double, 2> from{}, to{};
    std::string material;
    std::array<double, 2> height{0.0, 3.0}; // bottom, top
};

struct Polygon {
    std::vector<std::array<double, 2>> points;
    std::string material;
    std::array<double, 2> height{0.0, 3.0};
};

struct Reflector {
    std::array<double, 3> position{};
    double rcsDbsm = 10.0;
};

struct Mover {
    std::vector<std::array<double, 2>> path;
    double speedMps = 1.0;
    double rcsDbsm = 0.0;
    bool loop = false;
    double z = -1;  // height of the target; negative = the sensor's height
};

struct Waypoint {
    double t = 0, x = 0, y = 0, headingDeg = 0;
};

struct Trajectory {
    double mountDeg = 0;
    std::vector<Waypoint> waypoints;
    std::optional<std::array<double, 2>> sweeper; // amplitude_deg, period_s
};

struct SensorSpec {
    std::array<double, 3> position{0.0, 0.0, 1.3};
    double headingDeg = 0;
    double azimuthHpbwDeg = 26.0;
    bool lambdaElevation = true;     // "lambda" pattern, else Gaussian of elevationHpbwDeg
    double elevationHpbwDeg = 30.0;
    double noiseFloorDb = -75.0;
};

struct Scene {
    std::string name;
    std::uint64_t seed = 0;
    SensorSpec sensor;
    std::vector<Wall> walls;
    std::vector<Polygon> polygons;
    std::vector<Reflector> reflectors;
    std::vector<Mover> movers;
    std::map<std::string, Material> materials; // built-in table merged with the scene's own
    double sampleDistanceM = 3.0;
    std::optional<Trajectory> trajectory;
};

// The built-in materials table of scene.md.
const std::map<std::string, Material> &builtinMaterials();

// Parse and validate a scene. On failure returns false and `error` names the JSON path and
// what is allowed, e.g. `walls[3].material: unknown material "brik"; known: paper, ...`;
// `out` is then untouched.
bool parseScene(const nlohmann::json &json, Scene &out, std::string &error);
bool parseSceneText(const std::string &text, Scene &out, std::string &error);  // JSON syntax errors too
bool loadSceneFile(const std::string &path, Scene &out, std::string &error);  // file errors too

} // namespace radar::sim
