#pragma once
// Backend "sim": the physical simulator (core/sim) with simulated pan-tilt unit, sweeper and
// linear stage, and the SIMulation:* commands. When the simulator library is not part of the
// build, it falls back to closed-form tones for the scene's reflectors.
//
// Two locks, so that the network thread never waits for an acquisition (which a big scene can
// make slow): m_mutex is the acquisition's, held while the simulator runs; m_stateMutex guards
// the small Controls the SIMulation:* commands set and read (scene name, sensor, sample, drive,
// a new scene or seed waiting to be taken up). acquire() takes what waits at its start, so every
// acquisition sees one consistent state.

#include "backend.h"

#include <memory>
#include <mutex>
#include <string>

namespace radar::server {

class SimBackend : public Backend, public SimulationControl {
public:
    // scenePath empty: `defaultScenePath` if that file exists, else a built-in scene.
    SimBackend(std::string scenePath, std::string defaultScenePath);
    ~SimBackend() override;

    std::string model() const override { return "Lambda-SIM"; }
    std::string serial() const override { return "SIM0001"; }
    bool open(std::string &error) override;
    bool configure(const RadarConfig &config, const DerivedParams &derived, std::string &error) override;
    bool acquire(AcquireContext &context, std::vector<std::int16_t> &codes, std::string &error) override;
    bool hasMotion() const override { return true; }
    SimulationControl *simulation() override { return this; }
    std::optional<Pose> drivenPose(double tS) const override;

    bool setSceneText(const std::string &json, std::string &error) override;
    std::string sceneName() const override;
    void setSensor(double x, double y, double z, double headingDeg) override;
    std::optional<std::array<double, 4>> sensor() const override;
    bool setSample(const std::optional<std::string> &material, std::string &error) override;
    bool setDrive(bool on, double nowS, std::string &error) override;
    bool drive() const override;
    void setSeed(std::uint64_t seed) override;

    struct Impl;
    struct Controls;

private:
    struct AcquireState;
    AcquireState takeControls() const;

    std::string m_scenePath;
    std::string m_defaultScenePath;
    mutable std::mutex m_mutex;      // the acquisition: guards m_impl
    std::unique_ptr<Impl> m_impl;
    mutable std::mutex m_stateMutex; // the commands: guards m_controls, never held for long
    std::unique_ptr<Controls> m_controls;
};

} // namespace radar::server
