#include "simbackend.h"

#include "jsonparse.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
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
    std::unique_ptr<sim::Simulator> simulator;
    RadarConfig config;
    DerivedParams derived;
};

struct SimBackend::Controls {
    std::string sceneName;
    std::set<std::string> materials; // the scene's, for SIM:SAMP's check
    bool hasTrajectory = false;
    sim::SensorState base;           // position, heading and sample, before devices and drive
    bool drive = false;
    double driveStartS = 0;
    std::unique_ptr<sim::Simulator> nextSimulator; // SIM:SCEN, not yet taken up
    std::optional<std::uint64_t> nextSeed;          // SIM:SEED, not yet taken up

    // A new scene: the sensor back at the scene's pose, no sample, no drive.
    void adopt(const sim::Simulator &simulator)
    {
        sceneName = simulator.scene().name;
        materials.clear();
        for (const auto &[name, m] : simulator.scene().materials)
            materials.insert(name);
        hasTrajectory = simulator.hasTrajectory();
        base = simulator.initialState();
        drive = false;
    }
};

// What one acquisition uses of the controls, copied under the short lock.
struct SimBackend::AcquireState {
    sim::SensorState base;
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
    auto impl = std::make_unique<Impl>();
    impl->simulator = std::make_unique<sim::Simulator>(std::move(scene));
    auto controls = std::make_unique<Controls>();
    controls->adopt(*impl->simulator);
    std::lock_guard lock(m_mutex);
    std::lock_guard stateLock(m_stateMutex);
    m_impl = std::move(impl);
    m_controls = std::move(controls);
    return true;
}

bool SimBackend::configure(const RadarConfig &config, const DerivedParams &derived, std::string &)
{
    std::lock_guard lock(m_mutex);
    m_impl->config = config;
    m_impl->derived = derived;
    return true;
}

// Called with m_mutex held (acquisition thread): takes up a new scene or seed and copies the
// controls. Only *m_impl and *m_controls change, which is why a const caller (drivenPose) may.
SimBackend::AcquireState SimBackend::takeControls() const
{
    std::unique_ptr<sim::Simulator> replaced; // freed after the short lock is released
    AcquireState state;
    std::lock_guard lock(m_stateMutex);
    Controls &c = *m_controls;
    if (c.nextSimulator) {
        replaced = std::move(m_impl->simulator);
        m_impl->simulator = std::move(c.nextSimulator);
    }
    if (c.nextSeed) {
        m_impl->simulator->setSeed(*c.nextSeed);
        c.nextSeed.reset();
    }
    state.base = c.base;
    state.drive = c.drive;
    state.driveStartS = c.driveStartS;
    return state;
}

namespace {

// The frame carries the pose and sweeper angle the simulator used: a trajectory's sweeper
// replaces the sweeper device's angle, so the device's must not be stamped (issue 13).
void stampDrive(const sim::SensorState &state, AcquireContext &context)
{
    context.sweeperDeg = state.sweeperDeg;
    context.pose.x = static_cast<float>(state.x);
    context.pose.y = static_cast<float>(state.y);
    context.pose.z = static_cast<float>(state.z);
    context.pose.headingDeg = static_cast<float>(state.headingDeg);
}

} // namespace

bool SimBackend::acquire(AcquireContext &context, std::vector<std::int16_t> &codes, std::string &)
{
    std::lock_guard lock(m_mutex);
    AcquireState controls = takeControls();
    sim::SensorState state = controls.base;
    state.panDeg = context.panDeg;
    state.tiltDeg = context.tiltDeg;
    state.sweeperDeg = context.sweeperDeg;
    state.stageM = context.stageM;
    if (controls.drive) {
        state = m_impl->simulator->trajectoryState(context.tS - controls.driveStartS, state);
        stampDrive(state, context);
    }
    m_impl->simulator->acquire(m_impl->config, m_impl->derived, context.tS, state, codes);
    return true;
}

std::optional<Pose> SimBackend::drivenPose(double tS) const
{
    std::lock_guard lock(m_mutex);
    if (!m_impl)
        return std::nullopt;
    AcquireState controls = takeControls();
    if (!controls.drive)
        return std::nullopt;
    sim::SensorState s = m_impl->simulator->trajectoryState(tS - controls.driveStartS, controls.base);
    Pose p;
    p.x = static_cast<float>(s.x);
    p.y = static_cast<float>(s.y);
    p.z = static_cast<float>(s.z);
    p.headingDeg = static_cast<float>(s.headingDeg);
    return p;
}

// Runs on the server's task worker: parsing and building the echo model of a big scene take
// neither the network thread's time nor the acquisition's lock. The next acquisition takes it up.
bool SimBackend::setSceneText(const std::string &json, std::string &error)
{
    sim::Scene scene;
    if (!sim::parseSceneText(json, scene, error))
        return false;
    auto next = std::make_unique<sim::Simulator>(std::move(scene));
    std::unique_ptr<sim::Simulator> superseded; // freed after the short lock is released
    std::lock_guard lock(m_stateMutex);
    m_controls->adopt(*next);
    m_controls->nextSeed.reset(); // the scene brings its own seed
    superseded = std::move(m_controls->nextSimulator);
    m_controls->nextSimulator = std::move(next);
    return true;
}

std::string SimBackend::sceneName() const
{
    std::lock_guard lock(m_stateMutex);
    return m_controls ? m_controls->sceneName : std::string();
}

void SimBackend::setSensor(double x, double y, double z, double headingDeg)
{
    std::lock_guard lock(m_stateMutex);
    m_controls->base.x = x;
    m_controls->base.y = y;
    m_controls->base.z = z;
    m_controls->base.headingDeg = headingDeg;
}

std::optional<std::array<double, 4>> SimBackend::sensor() const
{
    std::lock_guard lock(m_stateMutex);
    const sim::SensorState &b = m_controls->base;
    return std::array<double, 4>{b.x, b.y, b.z, b.headingDeg};
}

bool SimBackend::setSample(const std::optional<std::string> &material, std::string &error)
{
    std::lock_guard lock(m_stateMutex);
    if (material && !m_controls->materials.count(*material)) {
        error = "unknown material \"" + *material + "\"; known:";
        for (const auto &name : m_controls->materials)
            error += " " + name;
        error += ", or NONE";
        return false;
    }
    m_controls->base.sampleMaterial = material;
    return true;
}

bool SimBackend::setDrive(bool on, double nowS, std::string &error)
{
    std::lock_guard lock(m_stateMutex);
    if (on && !m_controls->hasTrajectory) {
        error = "scene \"" + m_controls->sceneName + "\" has no trajectory to drive";
        return false;
    }
    if (on && !m_controls->drive)
        m_controls->driveStartS = nowS;
    m_controls->drive = on;
    return true;
}

bool SimBackend::drive() const
{
    std::lock_guard lock(m_stateMutex);
    return m_controls->drive;
}

void SimBackend::setSeed(std::uint64_t seed)
{
    std::lock_guard lock(m_stateMutex);
    m_controls->nextSeed = seed;
}

#else // the simulator library is not built: closed-form tones for the scene's reflectors

struct SimBackend::Impl {
    std::vector<ToneTarget> sceneTargets{{4.0, 400.0}, {8.0, 250.0}};
    std::optional<std::string> sample;
    ToneGenerator tones;
    RadarConfig config;
    DerivedParams derived;
    void update() // under m_mutex: the tones take no time, the acquisition never waits long
    {
        auto t = sceneTargets;
        if (sample)
            t.push_back({3.0, 200.0});
        tones.setTargets(t);
    }
};

struct SimBackend::Controls {
    std::string sceneName = "built-in";
};

SimBackend::SimBackend(std::string scenePath, std::string defaultScenePath)
    : m_scenePath(std::move(scenePath)), m_defaultScenePath(std::move(defaultScenePath)), m_impl(std::make_unique<Impl>()),
      m_controls(std::make_unique<Controls>())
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
    nlohmann::json j;
    if (!parseJson(json, j, error, {.root = "scene"}))
        return false;
    if (!j.is_object()) {
        error = "scene: not a JSON object";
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
    std::string name = j["name"].get<std::string>();
    {
        std::lock_guard lock(m_mutex);
        m_impl->sceneTargets = targets;
        m_impl->update();
    }
    std::lock_guard lock(m_stateMutex);
    m_controls->sceneName = std::move(name);
    return true;
}

std::string SimBackend::sceneName() const
{
    std::lock_guard lock(m_stateMutex);
    return m_controls->sceneName;
}

void SimBackend::setSensor(double, double, double, double) {}

std::optional<std::array<double, 4>> SimBackend::sensor() const
{
    return std::nullopt; // the tone fallback has no sensor pose
}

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
