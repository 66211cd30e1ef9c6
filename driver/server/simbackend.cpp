#include "simbackend.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#ifdef RADAR_HAVE_SIM
#include "scene.h"
#include "simulator.h"
#else
#include "tonegenerator.h"
#endif

namespace radar::server {

#ifdef RADAR_HAVE_SIM

namespace {

// Used when no scene file is given and resources/scenes/default.json is missing: a wall and a
// corner reflector in front of the sensor.
sim::Scene builtinScene()
{
    sim::Scene s;
    s.name = "built-in";
    s.materials = sim::builtinMaterials();
    s.walls.push_back({{8.0, -4.0}, {8.0, 4.0}, "brick", {0.0, 3.0}});
    s.reflectors.push_back({{4.0, 0.0, 1.3}, 10.0});
    return s;
}

} // namespace

struct SimBackend::Impl {
    explicit Impl(sim::Scene scene) : simulator(std::move(scene)) { resetSensor(); }
    void resetSensor()
    {
        const auto &sensor = simulator.scene().sensor;
        base = {};
        base.x = sensor.position[0];
        base.y = sensor.position[1];
        base.z = sensor.position[2];
        base.headingDeg = sensor.headingDeg;
    }
    sim::Simulator simulator;
    sim::SensorState base;
    RadarConfig config;
    DerivedParams derived;
    bool drive = false;
    double driveStartS = 0;
};

SimBackend::SimBackend(std::string scenePath, std::string defaultScenePath)
    : m_scenePath(std::move(scenePath)), m_defaultScenePath(std::move(defaultScenePath))
{
}

SimBackend::~SimBackend() = default;

bool SimBackend::open(std::string &error)
{
    sim::Scene scene;
    std::string path = m_scenePath;
    if (path.empty() && !m_defaultScenePath.empty() && std::filesystem::exists(m_defaultScenePath))
        path = m_defaultScenePath;
    if (path.empty()) {
        scene = builtinScene();
    } else if (!sim::loadSceneFile(path, scene, error)) {
        error = "scene " + error; // loadSceneFile names the file
        return false;
    }
    std::lock_guard lock(m_mutex);
    m_impl = std::make_unique<Impl>(std::move(scene));
    return true;
}

bool SimBackend::configure(const RadarConfig &config, const DerivedParams &derived, std::string &)
{
    std::lock_guard lock(m_mutex);
    m_impl->config = config;
    m_impl->derived = derived;
    return true;
}

bool SimBackend::acquire(AcquireContext &context, std::vector<std::int16_t> &codes, std::string &)
{
    std::lock_guard lock(m_mutex);
    sim::SensorState state = m_impl->base;
    state.panDeg = context.panDeg;
    state.tiltDeg = context.tiltDeg;
    state.sweeperDeg = context.sweeperDeg;
    state.stageM = context.stageM;
    if (m_impl->drive)
        state = m_impl->simulator.trajectoryState(context.tS - m_impl->driveStartS, state);
    m_impl->simulator.acquire(m_impl->config, m_impl->derived, context.tS, state, codes);
    return true;
}

std::optional<Pose> SimBackend::drivenPose(double tS) const
{
    std::lock_guard lock(m_mutex);
    if (!m_impl || !m_impl->drive)
        return std::nullopt;
    sim::SensorState s = m_impl->simulator.trajectoryState(tS - m_impl->driveStartS, m_impl->base);
    Pose p;
    p.x = static_cast<float>(s.x);
    p.y = static_cast<float>(s.y);
    p.z = static_cast<float>(s.z);
    p.headingDeg = static_cast<float>(s.headingDeg);
    return p;
}

bool SimBackend::setSceneText(const std::string &json, std::string &error)
{
    sim::Scene scene;
    if (!sim::parseSceneText(json, scene, error))
        return false;
    std::lock_guard lock(m_mutex);
    m_impl->simulator.setScene(std::move(scene));
    m_impl->resetSensor();
    m_impl->drive = false;
    return true;
}

std::string SimBackend::sceneName() const
{
    std::lock_guard lock(m_mutex);
    return m_impl->simulator.scene().name;
}

void SimBackend::setSensor(double x, double y, double z, double headingDeg)
{
    std::lock_guard lock(m_mutex);
    m_impl->base.x = x;
    m_impl->base.y = y;
    m_impl->base.z = z;
    m_impl->base.headingDeg = headingDeg;
}

bool SimBackend::setSample(const std::optional<std::string> &material, std::string &error)
{
    std::lock_guard lock(m_mutex);
    if (material) {
        const auto &known = m_impl->simulator.scene().materials;
        if (!known.count(*material)) {
            error = "unknown material \"" + *material + "\"; known:";
            for (const auto &[name, m] : known)
                error += " " + name;
            error += ", or NONE";
            return false;
        }
    }
    m_impl->base.sampleMaterial = material;
    return true;
}

bool SimBackend::setDrive(bool on, double nowS, std::string &error)
{
    std::lock_guard lock(m_mutex);
    if (on && !m_impl->simulator.hasTrajectory()) {
        error = "scene \"" + m_impl->simulator.scene().name + "\" has no trajectory to drive";
        return false;
    }
    if (on && !m_impl->drive)
        m_impl->driveStartS = nowS;
    m_impl->drive = on;
    return true;
}

bool SimBackend::drive() const
{
    std::lock_guard lock(m_mutex);
    return m_impl->drive;
}

void SimBackend::setSeed(std::uint64_t seed)
{
    std::lock_guard lock(m_mutex);
    m_impl->simulator.setSeed(seed);
}

#else // the simulator library is not built: closed-form tones for the scene's reflectors

struct SimBackend::Impl {
    std::string name = "built-in";
    std::vector<ToneTarget> sceneTargets{{4.0, 400.0}, {8.0, 250.0}};
    std::optional<std::string> sample;
    ToneGenerator tones;
    RadarConfig config;
    DerivedParams derived;
    void update()
    {
        auto t = sceneTargets;
        if (sample)
            t.push_back({3.0, 200.0});
        tones.setTargets(t);
    }
};

SimBackend::SimBackend(std::string scenePath, std::string defaultScenePath)
    : m_scenePath(std::move(scenePath)), m_defaultScenePath(std::move(defaultScenePath)), m_impl(std::make_unique<Impl>())
{
}

SimBackend::~SimBackend() = default;

bool SimBackend::open(std::string &error)
{
    std::string path = m_scenePath;
    if (path.empty() && !m_defaultScenePath.empty() && std::filesystem::exists(m_defaultScenePath))
        path = m_defaultScenePath;
    if (!path.empty()) {
        std::ifstream in(path);
        if (!in) {
            error = "cannot read scene file " + path;
            return false;
        }
        std::stringstream ss;
        ss << in.rdbuf();
        if (!setSceneText(ss.str(), error)) {
            error = "scene " + path + ": " + error;
            return false;
        }
    }
    m_impl->update();
    return true;
}

bool SimBackend::configure(const RadarConfig &config, const DerivedParams &derived, std::string &)
{
    std::lock_guard lock(m_mutex);
    m_impl->config = config;
    m_impl->derived = derived;
    return true;
}

bool SimBackend::acquire(AcquireContext &context, std::vector<std::int16_t> &codes, std::string &)
{
    std::lock_guard lock(m_mutex);
    m_impl->tones.generate(m_impl->config, m_impl->derived, context.stageM, codes);
    return true;
}

std::optional<Pose> SimBackend::drivenPose(double) const
{
    return std::nullopt;
}

bool SimBackend::setSceneText(const std::string &json, std::string &error)
{
    nlohmann::json j = nlohmann::json::parse(json, nullptr, false);
    if (j.is_discarded() || !j.is_object()) {
        error = "$: not a JSON object";
        return false;
    }
    if (!j.contains("name") || !j["name"].is_string()) {
        error = "name: missing; a scene needs a string \"name\"";
        return false;
    }
    std::vector<ToneTarget> targets;
    if (j.contains("reflectors") && j["reflectors"].is_array()) {
        for (const auto &r : j["reflectors"]) {
            if (r.contains("position") && r["position"].is_array() && r["position"].size() >= 2 && r["position"][0].is_number() &&
                r["position"][1].is_number())
                targets.push_back({std::hypot(r["position"][0].get<double>(), r["position"][1].get<double>()), 400.0});
        }
    }
    std::lock_guard lock(m_mutex);
    m_impl->name = j["name"].get<std::string>();
    m_impl->sceneTargets = targets;
    m_impl->update();
    return true;
}

std::string SimBackend::sceneName() const
{
    std::lock_guard lock(m_mutex);
    return m_impl->name;
}

void SimBackend::setSensor(double, double, double, double) {}

bool SimBackend::setSample(const std::optional<std::string> &material, std::string &)
{
    std::lock_guard lock(m_mutex);
    m_impl->sample = material;
    m_impl->update();
    return true;
}

bool SimBackend::setDrive(bool on, double, std::string &error)
{
    if (on) {
        error = "this build has no simulator library: no trajectory to drive";
        return false;
    }
    return true;
}

bool SimBackend::drive() const
{
    return false;
}

void SimBackend::setSeed(std::uint64_t seed)
{
    std::lock_guard lock(m_mutex);
    m_impl->tones.setSeed(seed);
}

#endif

} // namespace radar::server
