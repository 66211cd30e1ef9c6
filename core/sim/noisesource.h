#pragma once
// Deterministic Gaussian noise: xoshiro256** seeded through splitmix64, Gaussian numbers by
// Marsaglia and Tsang's ziggurat (128 layers: one table look-up and compare for 99 % of the
// numbers, the exact tail otherwise). The same seed gives the same numbers on every platform
// (no std:: distributions, whose output is implementation-defined).

#include <cstdint>

namespace radar::sim {

// One step of splitmix64: advances `state` and returns a well-mixed 64-bit value (also the
// simulator's fixed per-scatterer phases).
std::uint64_t splitmix64(std::uint64_t &state);

class NoiseSource {
public:
    explicit NoiseSource(std::uint64_t seed = 0);
    std::uint64_t next();
    double uniform();  // [0, 1)
    double gaussian(); // mean 0, variance 1

private:
    double gaussianSlow(std::int32_t hz, int iz);
    double openUniform(); // (0, 1)

    std::uint64_t m_s[4]{};
};

} // namespace radar::sim
