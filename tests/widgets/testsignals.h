#pragma once
// Synthetic IF captures with closed-form content for the widget tests.

#include "derivedparams.h"
#include "frame.h"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace radar::widgets::test {

// A beat tone of a target at rangeM plus small deterministic noise.
inline Frame toneFrame(const RadarConfig &config, double rangeM, std::uint64_t seq, std::uint32_t configId,
                       double amplitude = 800.0)
{
    const DerivedParams d = derive(config);
    const double beatHz = rangeM / d.rangePerHzM;
    Frame f;
    f.seq = seq;
    f.tNs = 1'000'000'000ull + seq * 4'000'000ull;
    f.configId = configId;
    f.ifCodes.resize(static_cast<std::size_t>(config.adc.samples));
    std::uint32_t lcg = 12345u + static_cast<std::uint32_t>(seq);
    for (std::size_t n = 0; n < f.ifCodes.size(); ++n) {
        lcg = lcg * 1664525u + 1013904223u;
        const double noise = (static_cast<double>(lcg >> 8) / 16777216.0 - 0.5) * 6.0;
        const double v = amplitude * std::cos(2.0 * std::numbers::pi * beatHz * static_cast<double>(n) / d.sampleRateHz) + noise;
        f.ifCodes[n] = static_cast<std::int16_t>(std::lround(v));
    }
    return f;
}

} // namespace radar::widgets::test
