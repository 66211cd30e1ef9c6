#pragma once
// A scene's true geometry as flat surfaces in the ground plane: what the map-quality
// evaluation compares against and what the ideal range profiles are ray-cast from.

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <string>
#include <vector>

namespace radar::mapping {

struct Surface {
    double ax = 0, ay = 0, bx = 0, by = 0;
    double visibilityDeg = 26;    // full incidence-angle width of the specular echo (6.2.2)
    double reflectivityDb = 0;    // echo at normal incidence
    double transmittanceDb = -8;  // two-way loss of what is seen through it
    double diffuseDb = -40;       // echo floor at large incidence angles (ideal profiles)
    double length() const;
};

using GroundTruth = std::vector<Surface>;

// The walls and polygon edges of a scene document (docs/scene-format.md) with the material
// values of scene.md's built-in table or the scene's own "materials". On failure returns
// false and `error` names the JSON path; `out` is untouched.
bool groundTruthFromScene(const nlohmann::json &scene, GroundTruth &out, std::string &error);

// The scene's fixed reflectors (x, y), true point scatterers for the map-quality evaluation
// (movers are not: they pass). On failure returns false and `error` names the JSON path.
bool reflectorsFromScene(const nlohmann::json &scene, std::vector<std::array<double, 2>> &out, std::string &error);

// Distance from (x, y) to the nearest surface (infinity when there is none).
double distanceToTruth(const GroundTruth &truth, double x, double y);

} // namespace radar::mapping
