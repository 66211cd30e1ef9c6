#include "simulator.h"

#include "calibration.h"
#include "echomodel.h"
#include "ifsynthesizer.h"
#include "noisesource.h"
#include "trajectory.h"

#include <cmath>

namespace radar::sim {

struct Simulator::Cache {
    RadarConfig config;
    IfSynthesizer synth;
    MaterialFactors factors;
};

Simulator::Simulator(Scene scene)
{
    setScene(std::move(scene));
}

void Simulator::setScene(Scene scene)
{
    m_scene = std::move(scene);
    m_model = std::make_shared<const EchoModel>(m_scene);
    m_cache.reset();
    setSeed(m_scene.seed);
}

void Simulator::setSeed(std::uint64_t seed)
{
    m_seed = seed;
    m_acquisitions = 0;
}

const Simulator::Cache &Simulator::cacheFor(const RadarConfig &config, const DerivedParams &derived) const
{
    if (!m_cache || !(m_cache->config == config)) {
        auto cache = std::make_shared<Cache>();
        cache->config = config;
        cache->synth = IfSynthesizer(config, derived);
        cache->factors = calibrateMaterials(*m_model, m_scene.sampleDistanceM, config, derived, cache->synth);
        m_cache = std::move(cache);
    }
    return *m_cache;
}

void Simulator::acquire(const RadarConfig &config, const DerivedParams &derived, double tS, const SensorState &state,
                        std::vector<std::int16_t> &codes)
{
    const Cache &c = cacheFor(config, derived);
    m_model->echoes(state, tS, c.factors, m_echoes);
    c.synth.synthesize(m_echoes, m_signal);
    // Every acquisition has its own stream, so the samples depend only on the seed and the
    // number of acquisitions since it was set.
    NoiseSource noise(m_seed * 0x9e3779b97f4a7c15ULL + m_acquisitions++);
    c.synth.digitise(m_signal, m_scene.sensor.noiseFloorDb, noise, codes);
}

std::vector<Echo> Simulator::visibleEchoes(const RadarConfig &config, const DerivedParams &derived, double tS,
                                           const SensorState &state) const
{
    const Cache &c = cacheFor(config, derived);
    std::vector<Echo> echoes;
    m_model->echoes(state, tS, c.factors, echoes);
    for (Echo &e : echoes)
        e.levelDb = 20.0 * std::log10(std::max(1e-15, e.amplitude * std::abs(c.synth.toneGain(e.rangeM))));
    return echoes;
}

SensorState Simulator::initialState() const
{
    SensorState s;
    s.x = m_scene.sensor.position[0];
    s.y = m_scene.sensor.position[1];
    s.z = m_scene.sensor.position[2];
    s.headingDeg = m_scene.sensor.headingDeg;
    return s;
}

SensorState Simulator::trajectoryState(double tS, const SensorState &base) const
{
    if (!m_scene.trajectory)
        return base;
    SensorState s = base;
    const RobotPose pose = trajectoryPose(*m_scene.trajectory, tS);
    s.x = pose.x;
    s.y = pose.y;
    s.headingDeg = pose.headingDeg + m_scene.trajectory->mountDeg;
    if (m_scene.trajectory->sweeper)
        s.sweeperDeg = sweeperAngle(*m_scene.trajectory, tS);
    return s;
}

bool Simulator::hasTrajectory() const
{
    return m_scene.trajectory.has_value() && !m_scene.trajectory->waypoints.empty();
}

double Simulator::trajectoryDuration() const
{
    return hasTrajectory() ? m_scene.trajectory->waypoints.back().t : 0.0;
}

} // namespace radar::sim
