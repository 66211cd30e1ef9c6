#pragma once
// CONTRACT HEADER (written by the lead so driver/ can build against it; the simulator's author
// may add to it but not change what is here).
//
// The physical FMCW radar simulator: one acquisition = one fresh modulation cycle, as on the
// real module. Deterministic: the same scene, seed and call sequence give the same samples.
// Not thread-safe (it keeps per-configuration caches and scratch buffers): one per thread.
// The model is described in docs/scene-format.md.

#include "derivedparams.h"
#include "echo.h"
#include "radarconfig.h"
#include "scene.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace radar::sim {

class EchoModel;

// Where the sensor is and where its devices point at the time of an acquisition.
struct SensorState {
    double x = 0, y = 0, z = 1.3;   // sensor position, metres (z = mounting height)
    double headingDeg = 0;          // boresight azimuth in the world frame before pan/sweeper
    double panDeg = 0;              // pan-tilt unit pan (adds to heading)
    double tiltDeg = 0;             // pan-tilt unit tilt (elevation of the boresight)
    double sweeperDeg = 0;          // sweeper platform angle (adds to heading)
    double stageM = 0;              // linear stage offset along the boresight
    std::optional<std::string> sampleMaterial; // SIMulation:SAMPle, placed at scene.sample.distanceM
};

class Simulator {
public:
    explicit Simulator(Scene scene);

    const Scene &scene() const { return m_scene; }
    void setScene(Scene scene);              // also resets the noise generator to the scene's seed
    void setSeed(std::uint64_t seed);        // SIMulation:SEED

    // One acquisition at simulation time tS (seconds; movers move with it) for the given
    // configuration: fills `codes` with config.adc.samples signed 12-bit ADC codes, decimated
    // by the divider the way the server does it.
    void acquire(const RadarConfig &config, const DerivedParams &derived, double tS, const SensorState &state,
                 std::vector<std::int16_t> &codes);

    // The sensor state a drive along the scene's trajectory has at time tS (pose, mount angle
    // and sweeper applied); the state passed in supplies what the trajectory does not set.
    SensorState trajectoryState(double tS, const SensorState &base) const;
    bool hasTrajectory() const;
    double trajectoryDuration() const;

    // Added by the simulator (not part of the lead's contract):
    // The scene's initial sensor pose (sensor.position, sensor.heading_deg) as a state.
    SensorState initialState() const;
    // Ground truth: the echoes the beam sees in this state at time tS (beam pattern, materials,
    // occlusion, multipath applied), each with its range and its expected tone level in dBFS
    // (levelDb) for the configuration. Deterministic, no noise, does not advance the noise.
    std::vector<Echo> visibleEchoes(const RadarConfig &config, const DerivedParams &derived, double tS,
                                    const SensorState &state) const;
    std::uint64_t seed() const { return m_seed; }
    std::uint64_t acquisitionCount() const { return m_acquisitions; } // since the last seed/scene

private:
    Scene m_scene;
    std::uint64_t m_seed = 0;
    std::uint64_t m_acquisitions = 0;
    // the simulator's author adds what it needs here
    struct Cache;   // per configuration: IF synthesis and the material calibration
    const Cache &cacheFor(const RadarConfig &config, const DerivedParams &derived) const;
    std::shared_ptr<const EchoModel> m_model;
    mutable std::shared_ptr<const Cache> m_cache;
    std::vector<Echo> m_echoes;   // scratch, reused per acquisition
    std::vector<double> m_signal; // scratch
};

} // namespace radar::sim
