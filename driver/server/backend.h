#pragma once
// What the server needs from a radar front end: identity, one acquisition for a configuration,
// and optionally motion devices and simulation controls. The acquisition thread is the only
// caller of configure() and acquire().

#include "derivedparams.h"
#include "frame.h"
#include "radarconfig.h"
#include "simulationcontrol.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace radar::server {

// Where the mount and its devices are when an acquisition starts.
struct AcquireContext {
    double tS = 0;          // seconds since the server started
    double panDeg = 0;
    double tiltDeg = 0;
    double sweeperDeg = 0;
    double stageM = 0;
    Pose pose;              // POSE input (NaN when unknown)
    // Set by a backend that serves recorded frames (replay): the frame's own configuration and
    // acquisition time, which the server adopts for this frame.
    std::optional<RadarConfig> recordedConfig;
    std::optional<std::uint64_t> recordedTimeNs;
};

class Backend {
public:
    virtual ~Backend() = default;
    virtual std::string model() const = 0;   // *IDN? model field, e.g. "Lambda-SIM"
    virtual std::string serial() const { return "0"; }
    virtual bool open(std::string &error) = 0;
    // Called at an acquisition boundary when the configuration changed (and before the first).
    virtual bool configure(const RadarConfig &config, const DerivedParams &derived, std::string &error) = 0;
    // One acquisition: a fresh modulation cycle, config.adc.samples decimated codes.
    // A backend may update `context` with what it knows better (replay: recorded pose, angles,
    // configuration and time).
    virtual bool acquire(AcquireContext &context, std::vector<std::int16_t> &codes, std::string &error) = 0;
    // Whether PTU, sweeper and stage exist (simulated ones move at finite speed).
    virtual bool hasMotion() const { return false; }
    // True when acquire() returns at once and the server must pace to the module's rate.
    virtual bool needsPacing() const { return true; }
    virtual SimulationControl *simulation() { return nullptr; }
    // True when the configuration comes from the backend (replay): CONFigure commands are refused.
    virtual bool fixedConfiguration() const { return false; }
    // Sensor pose the backend itself knows (simulated drive), else nullopt.
    virtual std::optional<Pose> drivenPose(double /*tS*/) const { return std::nullopt; }
};

struct BackendOptions {
    std::string kind = "sim";
    std::string scenePath;
    std::string recordingPath;
    std::string spiDevice = "/dev/spidev1.0";
    std::string sourceDir;   // where resources/scenes/default.json is looked for
    bool fast = false;       // replay: as fast as possible instead of the recorded pace
};

// "sim", "fake", "spidev" (and "replay" when built); nullptr and a sentence otherwise.
std::unique_ptr<Backend> makeBackend(const BackendOptions &options, std::string &error);

} // namespace radar::server
