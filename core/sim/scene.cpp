#include "scene.h"

#include "jsonparse.h"
#include "jsonreader.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace radar::sim {
namespace {

using nlohmann::json;
using namespace radar::sim::json;

constexpr const char *kFormat = "radar-scene/1";

const Range kDb{-200.0, 0.0};
const Range kAngleWidth{0.0, 180.0, true, false};
const Range kAnyAngle{-1.0e6, 1.0e6};
const Range kRcs{-60.0, 60.0};

// Limits that keep one acquisition well under a millisecond (the echo model is quadratic in the
// surfaces: every path is checked against every surface). Far beyond any room the sensor sees.
constexpr std::size_t kMaxWalls = 2000;
constexpr std::size_t kMaxPolygons = 1000;
constexpr std::size_t kMaxPolygonPoints = 200;
constexpr std::size_t kMaxSurfaces = 4000;
constexpr std::size_t kMaxReflectors = 1000;
constexpr std::size_t kMaxMovers = 200;
constexpr std::size_t kMaxPathPoints = 1000;
constexpr std::size_t kMaxWaypoints = 100000;
constexpr std::size_t kMaxMaterials = 200;
constexpr std::uintmax_t kMaxFileBytes = 64u << 20;

const json *find(const json &object, const char *key)
{
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
}

std::string knownMaterials(const std::map<std::string, Material> &materials)
{
    std::string list;
    for (const auto &[name, m] : builtinMaterials())
        list += (list.empty() ? "" : ", ") + name;
    for (const auto &[name, m] : materials)
        if (!builtinMaterials().count(name))
            list += ", " + name;
    return list + " or one defined under \"materials\"";
}

Material parseMaterial(const json &v, const std::string &path, const Material *base)
{
    checkKeys(v, path, {"transmittance_db", "reflectivity_db", "visibility_deg", "diffuse_db"});
    Material m = base ? *base : Material{};
    const char *required[] = {"transmittance_db", "reflectivity_db"};
    for (const char *key : required)
        if (!base && !find(v, key))
            fail(member(path, key), "missing; a new material needs transmittance_db and reflectivity_db (dB, <= 0)");
    if (const json *x = find(v, "transmittance_db"))
        m.transmittanceDb = number(*x, member(path, "transmittance_db"), kDb);
    if (const json *x = find(v, "reflectivity_db"))
        m.reflectivityDb = number(*x, member(path, "reflectivity_db"), Range{-200.0, 10.0});
    if (const json *x = find(v, "visibility_deg"))
        m.visibilityDeg = number(*x, member(path, "visibility_deg"), kAngleWidth);
    if (const json *x = find(v, "diffuse_db"))
        m.diffuseDb = number(*x, member(path, "diffuse_db"), kDb);
    return m;
}

void parseMaterials(const json &v, Scene &s)
{
    requireObject(v, "materials");
    if (v.size() > kMaxMaterials)
        fail("materials", "defines " + std::to_string(v.size()) + " materials; allowed: at most " + std::to_string(kMaxMaterials));
    for (auto it = v.begin(); it != v.end(); ++it) {
        const std::string path = "materials." + shortText(it.key());
        if (it.key().empty() || it.key().size() > 64)
            fail(path, "a material name must have 1 to 64 characters");
        const auto builtin = builtinMaterials().find(it.key());
        s.materials[it.key()] = parseMaterial(it.value(), path, builtin == builtinMaterials().end() ? nullptr : &builtin->second);
    }
}

std::string materialName(const json &object, const std::string &path, const Scene &s)
{
    const json *v = find(object, "material");
    if (!v)
        fail(member(path, "material"), "missing; known: " + knownMaterials(s.materials));
    const std::string name = string(*v, member(path, "material"));
    if (!s.materials.count(name))
        fail(member(path, "material"), "unknown material \"" + shortText(name) + "\"; known: " + knownMaterials(s.materials));
    return name;
}

std::array<double, 2> parseHeight(const json &object, const std::string &path, std::array<double, 2> fallback)
{
    const json *v = find(object, "height");
    if (!v)
        return fallback;
    const std::array<double, 2> h = point2(*v, member(path, "height"));
    if (!(h[1] > h[0]))
        fail(member(path, "height"), "top must be above bottom; allowed: [bottom, top] in metres with top > bottom");
    return h;
}

void parseSensor(const json &v, SensorSpec &sensor)
{
    checkKeys(v, "sensor", {"position", "heading_deg", "azimuth_hpbw_deg", "elevation_pattern", "noise_floor_db"});
    if (const json *x = find(v, "position"))
        sensor.position = point3(*x, "sensor.position");
    if (const json *x = find(v, "heading_deg"))
        sensor.headingDeg = number(*x, "sensor.heading_deg", kAnyAngle);
    if (const json *x = find(v, "azimuth_hpbw_deg"))
        sensor.azimuthHpbwDeg = number(*x, "sensor.azimuth_hpbw_deg", Range{1.0, 120.0});
    if (const json *x = find(v, "elevation_pattern")) {
        if (x->is_string()) {
            if (x->get<std::string>() != "lambda")
                fail("sensor.elevation_pattern", "unknown pattern " + describe(*x) +
                                                     "; allowed: \"lambda\" or a Gaussian half-power width in degrees (1 to 120)");
            sensor.lambdaElevation = true;
        } else if (x->is_number()) {
            sensor.lambdaElevation = false;
            sensor.elevationHpbwDeg = number(*x, "sensor.elevation_pattern", Range{1.0, 120.0});
        } else {
            fail("sensor.elevation_pattern", "expected \"lambda\" or a number of degrees, got " + describe(*x));
        }
    }
    if (const json *x = find(v, "noise_floor_db"))
        sensor.noiseFloorDb = number(*x, "sensor.noise_floor_db", Range{-160.0, -10.0});
}

void parseWalls(const json &v, Scene &s)
{
    const json &walls = array(v, "walls", 0, kMaxWalls);
    for (std::size_t i = 0; i < walls.size(); ++i) {
        const std::string path = element("walls", i);
        checkKeys(walls[i], path, {"from", "to", "material", "height"});
        Wall w;
        if (!find(walls[i], "from") || !find(walls[i], "to"))
            fail(member(path, find(walls[i], "from") ? "to" : "from"), "missing; a wall needs from and to, [x, y] in metres");
        w.from = point2(walls[i]["from"], member(path, "from"));
        w.to = point2(walls[i]["to"], member(path, "to"));
        if (std::hypot(w.to[0] - w.from[0], w.to[1] - w.from[1]) < 1e-3)
            fail(member(path, "to"), "the wall has no length; from and to must be at least 1 mm apart");
        w.material = materialName(walls[i], path, s);
        w.height = parseHeight(walls[i], path, w.height);
        s.walls.push_back(w);
    }
}

void parsePolygons(const json &v, Scene &s)
{
    const json &polygons = array(v, "polygons", 0, kMaxPolygons);
    for (std::size_t i = 0; i < polygons.size(); ++i) {
        const std::string path = element("polygons", i);
        checkKeys(polygons[i], path, {"points", "material", "height"});
        if (!find(polygons[i], "points"))
            fail(member(path, "points"), "missing; a polygon needs at least 3 points [x, y]");
        Polygon p;
        const json &points = array(polygons[i]["points"], member(path, "points"), 3, kMaxPolygonPoints);
        for (std::size_t k = 0; k < points.size(); ++k)
            p.points.push_back(point2(points[k], element(member(path, "points"), k)));
        for (std::size_t k = 0; k < p.points.size(); ++k) {
            const auto &a = p.points[k], &b = p.points[(k + 1) % p.points.size()];
            if (std::hypot(b[0] - a[0], b[1] - a[1]) < 1e-3)
                fail(element(member(path, "points"), (k + 1) % p.points.size()), "repeats the previous point; edges must be at least 1 mm long");
        }
        std::size_t surfaces = s.walls.size() + p.points.size();
        for (const Polygon &q : s.polygons)
            surfaces += q.points.size();
        if (surfaces > kMaxSurfaces)
            fail(member(path, "points"), "the scene would have " + std::to_string(surfaces) +
                                             " surfaces (walls and polygon edges); allowed: at most " + std::to_string(kMaxSurfaces));
        p.material = materialName(polygons[i], path, s);
        p.height = parseHeight(polygons[i], path, p.height);
        s.polygons.push_back(p);
    }
}

void parseReflectors(const json &v, Scene &s)
{
    const json &reflectors = array(v, "reflectors", 0, kMaxReflectors);
    for (std::size_t i = 0; i < reflectors.size(); ++i) {
        const std::string path = element("reflectors", i);
        checkKeys(reflectors[i], path, {"position", "rcs_dbsm"});
        Reflector r;
        if (!find(reflectors[i], "position"))
            fail(member(path, "position"), "missing; a reflector needs [x, y, z] in metres");
        r.position = point3(reflectors[i]["position"], member(path, "position"));
        if (const json *x = find(reflectors[i], "rcs_dbsm"))
            r.rcsDbsm = number(*x, member(path, "rcs_dbsm"), kRcs);
        s.reflectors.push_back(r);
    }
}

void parseMovers(const json &v, Scene &s)
{
    const json &movers = array(v, "movers", 0, kMaxMovers);
    for (std::size_t i = 0; i < movers.size(); ++i) {
        const std::string path = element("movers", i);
        checkKeys(movers[i], path, {"path", "speed_mps", "rcs_dbsm", "loop", "z"});
        if (!find(movers[i], "path"))
            fail(member(path, "path"), "missing; a mover needs a path of at least 2 points [x, y]");
        Mover m;
        const json &points = array(movers[i]["path"], member(path, "path"), 2, kMaxPathPoints);
        for (std::size_t k = 0; k < points.size(); ++k)
            m.path.push_back(point2(points[k], element(member(path, "path"), k)));
        if (const json *x = find(movers[i], "speed_mps"))
            m.speedMps = number(*x, member(path, "speed_mps"), Range{0.0, 100.0});
        if (const json *x = find(movers[i], "rcs_dbsm"))
            m.rcsDbsm = number(*x, member(path, "rcs_dbsm"), kRcs);
        if (const json *x = find(movers[i], "loop"))
            m.loop = boolean(*x, member(path, "loop"));
        if (const json *x = find(movers[i], "z"))
            m.z = number(*x, member(path, "z"), Range{-100.0, 100.0});
        s.movers.push_back(m);
    }
}

void parseSample(const json &v, Scene &s)
{
    checkKeys(v, "sample", {"distance_m"});
    if (const json *x = find(v, "distance_m"))
        s.sampleDistanceM = number(*x, "sample.distance_m", Range{0.1, 100.0});
}

Waypoint parseWaypoint(const json &v, const std::string &path)
{
    checkKeys(v, path, {"t", "x", "y", "heading_deg"});
    Waypoint w;
    const char *keys[] = {"t", "x", "y"};
    for (const char *key : keys)
        if (!find(v, key))
            fail(member(path, key), "missing; a waypoint needs t (s), x, y (m) and optionally heading_deg");
    w.t = number(v["t"], member(path, "t"), Range{0.0, 1.0e7});
    w.x = number(v["x"], member(path, "x"), Range{-1.0e4, 1.0e4});
    w.y = number(v["y"], member(path, "y"), Range{-1.0e4, 1.0e4});
    if (const json *x = find(v, "heading_deg"))
        w.headingDeg = number(*x, member(path, "heading_deg"), kAnyAngle);
    return w;
}

void parseTrajectory(const json &v, Scene &s)
{
    checkKeys(v, "trajectory", {"mount_deg", "waypoints", "sweeper"});
    Trajectory t;
    if (const json *x = find(v, "mount_deg"))
        t.mountDeg = number(*x, "trajectory.mount_deg", kAnyAngle);
    if (!find(v, "waypoints"))
        fail("trajectory.waypoints", "missing; a trajectory needs at least one waypoint {t, x, y, heading_deg}");
    const json &points = array(v["waypoints"], "trajectory.waypoints", 1, kMaxWaypoints);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const std::string path = element("trajectory.waypoints", i);
        t.waypoints.push_back(parseWaypoint(points[i], path));
        if (i > 0 && !(t.waypoints[i].t > t.waypoints[i - 1].t))
            fail(member(path, "t"), "times must increase from waypoint to waypoint; previous is " + describe(points[i - 1]["t"]));
    }
    if (const json *x = find(v, "sweeper")) {
        checkKeys(*x, "trajectory.sweeper", {"amplitude_deg", "period_s"});
        if (!find(*x, "amplitude_deg") || !find(*x, "period_s"))
            fail(std::string("trajectory.sweeper.") + (find(*x, "amplitude_deg") ? "period_s" : "amplitude_deg"),
                 "missing; a sweeper needs amplitude_deg (0 to 180) and period_s (> 0)");
        t.sweeper = std::array<double, 2>{number((*x)["amplitude_deg"], "trajectory.sweeper.amplitude_deg", Range{0.0, 180.0}),
                                          number((*x)["period_s"], "trajectory.sweeper.period_s", Range{0.0, 1.0e6, true})};
    }
    s.trajectory = t;
}

void parseTop(const json &v, Scene &s)
{
    checkKeys(v, "", {"format", "name", "seed", "sensor", "walls", "polygons", "reflectors", "movers", "materials", "sample",
                      "trajectory"});
    if (!find(v, "format"))
        fail("format", std::string("missing; allowed: \"") + kFormat + "\"");
    if (string(v["format"], "format") != kFormat)
        fail("format", "unsupported format " + describe(v["format"]) + "; allowed: \"" + kFormat + "\"");
    if (!find(v, "name"))
        fail("name", "missing; a scene needs a name (1 to 200 characters)");
    s.name = string(v["name"], "name");
    if (s.name.empty() || s.name.size() > 200)
        fail("name", "must have 1 to 200 characters");
    if (const json *x = find(v, "seed"))
        s.seed = unsignedInteger(*x, "seed");
    if (const json *x = find(v, "sensor"))
        parseSensor(*x, s.sensor);
    // Materials first: walls and polygons may use the scene's own ones.
    if (const json *x = find(v, "materials"))
        parseMaterials(*x, s);
    if (const json *x = find(v, "walls"))
        parseWalls(*x, s);
    if (const json *x = find(v, "polygons"))
        parsePolygons(*x, s);
    if (const json *x = find(v, "reflectors"))
        parseReflectors(*x, s);
    if (const json *x = find(v, "movers"))
        parseMovers(*x, s);
    if (const json *x = find(v, "sample"))
        parseSample(*x, s);
    if (const json *x = find(v, "trajectory"))
        parseTrajectory(*x, s);
}

} // namespace

bool parseScene(const nlohmann::json &json, Scene &out, std::string &error)
{
    Scene scene;
    scene.materials = builtinMaterials();
    try {
        parseTop(json, scene);
    } catch (const SceneError &e) {
        error = e.what();
        return false;
    } catch (const nlohmann::json::exception &e) {
        error = std::string("scene: ") + e.what();
        return false;
    }
    out = std::move(scene);
    return true;
}

bool parseSceneText(const std::string &text, Scene &out, std::string &error)
{
    // Core's parser: syntax errors, 1e400 and deep nesting are refused with their JSON path
    // instead of an exception or a stack overflow.
    nlohmann::json json;
    if (!parseJson(text, json, error, {.root = "scene"}))
        return false;
    return parseScene(json, out, error);
}

bool loadSceneFile(const std::string &path, Scene &out, std::string &error)
{
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        error = path + ": is a directory, not a scene file";
        return false;
    }
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec && size > kMaxFileBytes) {
        error = path + ": the file has " + std::to_string(size) + " bytes; a scene file may have at most " +
                std::to_string(kMaxFileBytes);
        return false;
    }
    std::ifstream file(path, std::ios::binary);
    if (!file) {
        error = path + ": cannot open the scene file (missing or unreadable)";
        return false;
    }
    std::ostringstream text;
    text << file.rdbuf();
    if (file.bad()) {
        error = path + ": read error";
        return false;
    }
    std::string inner;
    if (!parseSceneText(text.str(), out, inner)) {
        error = path + ": " + inner;
        return false;
    }
    return true;
}

} // namespace radar::sim
