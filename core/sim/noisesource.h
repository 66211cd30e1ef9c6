#pragma once
// Deterministic Gaussian noise: xoshiro256** seeded through splitmix64, Marsaglia's polar
// method. The same seed gives the same numbers on every platform (no std:: distributions,
// whose output is implementation-defined).

#include <cstdint>

namespace radar::sim {

class NoiseSource {
public:
    explicit NoiseSource(std::uint64_t seed = 0);
    std::uint64_t next();
    double uniform();  // [0, 1)
    double gaussian(); // mean 0, variance 1

private:
    std::uint64_t m_s[4]{};
    double m_spare = 0;
    bool m_hasSpare = false;
};

} // namespace radar::sim
