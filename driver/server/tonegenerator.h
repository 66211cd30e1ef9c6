#pragma once
// A closed-form FMCW echo generator: point reflectors at given ranges give IF tones at
// f = 2 R BW / (c T) on the raw 590 ksps ADC grid, decimated by averaging DIV samples the way
// the server decimates, plus seeded Gaussian noise. The `fake` backend uses it, and the `sim`
// backend falls back to it when the simulator library is not built.

#include "derivedparams.h"
#include "radarconfig.h"

#include <cstdint>
#include <random>
#include <vector>

namespace radar::server {

struct ToneTarget {
    double rangeM = 5.0;
    double amplitude = 400.0; // ADC codes
};

class ToneGenerator {
public:
    ToneGenerator();
    void setTargets(std::vector<ToneTarget> targets) { m_targets = std::move(targets); }
    const std::vector<ToneTarget> &targets() const { return m_targets; }
    void setSeed(std::uint64_t seed) { m_rng.seed(seed); }
    void setNoise(double rmsCodes) { m_noise = rmsCodes; }
    // `offsetM` moves every target (a linear stage or sensor displacement along the boresight).
    void generate(const RadarConfig &config, const DerivedParams &derived, double offsetM, std::vector<std::int16_t> &codes);

private:
    std::vector<ToneTarget> m_targets;
    std::mt19937_64 m_rng;
    double m_noise = 2.0;
    std::vector<float> m_raw;
};

} // namespace radar::server
