#include "simtestsupport.h"

#include <algorithm>
#include <cmath>

namespace radar::sim::test {

Scene emptyScene(const std::string &name)
{
    Scene s;
    s.name = name;
    s.seed = 7;
    s.materials = builtinMaterials();
    return s;
}

Reflector reflectorAt(double x, double y, double z, double rcsDbsm)
{
    Reflector r;
    r.position = {x, y, z};
    r.rcsDbsm = rcsDbsm;
    return r;
}

double meanLevelAt(Simulator &sim, const RadarConfig &config, const SensorState &state, int bin, int count)
{
    const DerivedParams d = derive(config);
    IfProcessor processor(config);
    std::vector<std::int16_t> codes;
    double sum = 0;
    for (int i = 0; i < count; ++i) {
        sim.acquire(config, d, 0.0, state, codes);
        sum += processor.process(codes).power.at(static_cast<std::size_t>(bin));
    }
    return 10.0 * std::log10(sum / count);
}

double peakLevel(Simulator &sim, const RadarConfig &config, const SensorState &state, double fromM, double toM)
{
    const DerivedParams d = derive(config);
    IfProcessor processor(config);
    std::vector<std::int16_t> codes;
    sim.acquire(config, d, 0.0, state, codes);
    const Spectrum &s = processor.process(codes);
    double best = -400;
    for (int k = d.binOfRange(fromM); k <= d.binOfRange(toM); ++k)
        best = std::max(best, static_cast<double>(s.db.at(static_cast<std::size_t>(k))));
    return best;
}

double echoPower(Simulator &sim, const RadarConfig &config, const SensorState &state, double fromM, double toM)
{
    const DerivedParams d = derive(config);
    IfProcessor processor(config);
    std::vector<std::int16_t> codes;
    sim.acquire(config, d, 0.0, state, codes);
    const Spectrum &s = processor.process(codes);
    double sum = 0;
    for (int k = d.binOfRange(fromM); k <= d.binOfRange(toM); ++k)
        sum += s.power.at(static_cast<std::size_t>(k));
    return 10.0 * std::log10(sum);
}

std::string projectScene(const std::string &file)
{
    return std::string(RADAR_SOURCE_DIR) + "/resources/scenes/" + file;
}

} // namespace radar::sim::test
