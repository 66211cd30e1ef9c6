#include "groundtruth.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <map>

namespace radar::mapping {

namespace {

struct MaterialValues {
    double transmittanceDb, reflectivityDb, visibilityDeg;
};

// scene.md's built-in table (the simulator owns the full model; the evaluation needs only the
// geometry-relevant values).
const std::map<std::string, MaterialValues> &builtin()
{
    static const std::map<std::string, MaterialValues> table = {
        {"paper", {-0.139, -5.742, 26}},  {"polystyrene", {-0.124, -5.993, 26}}, {"cotton", {-1.001, -4.331, 26}},
        {"cardboard", {-2.779, -2.875, 26}}, {"glass", {-2.688, -2.768, 18}},   {"spruce", {-3.893, -5.073, 26}},
        {"aluminium", {-6.370, -1.703, 10}}, {"ytong", {-6.530, -0.371, 26}},   {"brick", {-8.347, -0.558, 26}},
    };
    return table;
}

bool point(const nlohmann::json &j, double &x, double &y)
{
    if (!j.is_array() || j.size() < 2 || !j[0].is_number() || !j[1].is_number())
        return false;
    x = j[0].get<double>();
    y = j[1].get<double>();
    return std::isfinite(x) && std::isfinite(y);
}

bool material(const nlohmann::json &scene, const nlohmann::json &item, const std::string &path, Surface &s,
              std::string &error)
{
    if (!item.contains("material") || !item["material"].is_string()) {
        error = path + ".material: expected a material name";
        return false;
    }
    const std::string name = item["material"].get<std::string>();
    MaterialValues v{-8, 0, 26};
    if (auto it = builtin().find(name); it != builtin().end())
        v = it->second;
    else if (!(scene.contains("materials") && scene["materials"].is_object() && scene["materials"].contains(name))) {
        error = path + ".material: unknown material \"" + name + "\"";
        return false;
    }
    if (scene.contains("materials") && scene["materials"].is_object() && scene["materials"].contains(name)) {
        const auto &m = scene["materials"][name];
        if (m.contains("transmittance_db") && m["transmittance_db"].is_number())
            v.transmittanceDb = m["transmittance_db"].get<double>();
        if (m.contains("reflectivity_db") && m["reflectivity_db"].is_number())
            v.reflectivityDb = m["reflectivity_db"].get<double>();
        if (m.contains("visibility_deg") && m["visibility_deg"].is_number())
            v.visibilityDeg = m["visibility_deg"].get<double>();
    }
    s.transmittanceDb = v.transmittanceDb;
    s.reflectivityDb = v.reflectivityDb;
    s.visibilityDeg = v.visibilityDeg;
    return true;
}

} // namespace

double Surface::length() const { return std::hypot(bx - ax, by - ay); }

bool groundTruthFromScene(const nlohmann::json &scene, GroundTruth &out, std::string &error)
{
    if (!scene.is_object()) {
        error = "scene: expected a JSON object";
        return false;
    }
    GroundTruth truth;
    if (scene.contains("walls")) {
        if (!scene["walls"].is_array()) {
            error = "walls: expected an array";
            return false;
        }
        for (std::size_t i = 0; i < scene["walls"].size(); ++i) {
            const auto &w = scene["walls"][i];
            const std::string path = "walls[" + std::to_string(i) + "]";
            Surface s;
            if (!w.is_object() || !point(w.value("from", nlohmann::json()), s.ax, s.ay)
                || !point(w.value("to", nlohmann::json()), s.bx, s.by)) {
                error = path + ": expected \"from\" and \"to\" as [x, y] in metres";
                return false;
            }
            if (!material(scene, w, path, s, error))
                return false;
            truth.push_back(s);
        }
    }
    if (scene.contains("polygons")) {
        if (!scene["polygons"].is_array()) {
            error = "polygons: expected an array";
            return false;
        }
        for (std::size_t i = 0; i < scene["polygons"].size(); ++i) {
            const auto &poly = scene["polygons"][i];
            const std::string path = "polygons[" + std::to_string(i) + "]";
            if (!poly.is_object() || !poly.contains("points") || !poly["points"].is_array() || poly["points"].size() < 3) {
                error = path + ".points: expected at least three [x, y] points";
                return false;
            }
            Surface proto;
            if (!material(scene, poly, path, proto, error))
                return false;
            const auto &pts = poly["points"];
            for (std::size_t k = 0; k < pts.size(); ++k) {
                Surface s = proto;
                if (!point(pts[k], s.ax, s.ay) || !point(pts[(k + 1) % pts.size()], s.bx, s.by)) {
                    error = path + ".points[" + std::to_string(k) + "]: expected [x, y] in metres";
                    return false;
                }
                truth.push_back(s);
            }
        }
    }
    out = std::move(truth);
    return true;
}

bool reflectorsFromScene(const nlohmann::json &scene, std::vector<std::array<double, 2>> &out, std::string &error)
{
    std::vector<std::array<double, 2>> points;
    if (scene.is_object() && scene.contains("reflectors")) {
        if (!scene["reflectors"].is_array()) {
            error = "reflectors: expected an array";
            return false;
        }
        for (std::size_t i = 0; i < scene["reflectors"].size(); ++i) {
            const auto &r = scene["reflectors"][i];
            double x = 0, y = 0;
            if (!r.is_object() || !point(r.value("position", nlohmann::json()), x, y)) {
                error = "reflectors[" + std::to_string(i) + "].position: expected [x, y, z] in metres";
                return false;
            }
            points.push_back({x, y});
        }
    }
    out = std::move(points);
    return true;
}

double distanceToTruth(const GroundTruth &truth, double x, double y)
{
    double best = std::numeric_limits<double>::infinity();
    for (const Surface &s : truth) {
        const double ex = s.bx - s.ax, ey = s.by - s.ay;
        const double len2 = ex * ex + ey * ey;
        double t = len2 > 0 ? ((x - s.ax) * ex + (y - s.ay) * ey) / len2 : 0.0;
        t = std::fmax(0.0, std::fmin(1.0, t));
        best = std::fmin(best, std::hypot(x - (s.ax + t * ex), y - (s.ay + t * ey)));
    }
    return best;
}

} // namespace radar::mapping
