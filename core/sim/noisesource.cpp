#include "noisesource.h"

#include <cmath>
#include <cstdlib>

namespace radar::sim {

std::uint64_t splitmix64(std::uint64_t &x)
{
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

namespace {

std::uint64_t rotl(std::uint64_t x, int k)
{
    return (x << k) | (x >> (64 - k));
}

struct Ziggurat {
    std::uint32_t k[128];
    double w[128], f[128];
};

// Marsaglia & Tsang (2000), "The ziggurat method for generating random variables", rnor tables.
const Ziggurat &ziggurat()
{
    static const Ziggurat z = [] {
        Ziggurat t{};
        const double m1 = 2147483648.0, vn = 9.91256303526217e-3;
        double dn = 3.442619855899, tn = dn;
        const double q = vn / std::exp(-0.5 * dn * dn);
        t.k[0] = static_cast<std::uint32_t>((dn / q) * m1);
        t.k[1] = 0;
        t.w[0] = q / m1;
        t.w[127] = dn / m1;
        t.f[0] = 1.0;
        t.f[127] = std::exp(-0.5 * dn * dn);
        for (int i = 126; i >= 1; --i) {
            dn = std::sqrt(-2.0 * std::log(vn / dn + std::exp(-0.5 * dn * dn)));
            t.k[i + 1] = static_cast<std::uint32_t>((dn / tn) * m1);
            tn = dn;
            t.f[i] = std::exp(-0.5 * dn * dn);
            t.w[i] = dn / m1;
        }
        return t;
    }();
    return z;
}

} // namespace

NoiseSource::NoiseSource(std::uint64_t seed)
{
    for (auto &s : m_s)
        s = splitmix64(seed);
}

std::uint64_t NoiseSource::next()
{
    const std::uint64_t result = rotl(m_s[1] * 5, 7) * 9;
    const std::uint64_t t = m_s[1] << 17;
    m_s[2] ^= m_s[0];
    m_s[3] ^= m_s[1];
    m_s[1] ^= m_s[2];
    m_s[0] ^= m_s[3];
    m_s[2] ^= t;
    m_s[3] = rotl(m_s[3], 45);
    return result;
}

double NoiseSource::uniform()
{
    return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

double NoiseSource::openUniform()
{
    return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53;
}

double NoiseSource::gaussian()
{
    const Ziggurat &z = ziggurat();
    const auto hz = static_cast<std::int32_t>(next() >> 32);
    const int iz = hz & 127;
    if (static_cast<std::uint32_t>(std::abs(static_cast<std::int64_t>(hz))) < z.k[iz])
        return hz * z.w[iz];
    return gaussianSlow(hz, iz);
}

double NoiseSource::gaussianSlow(std::int32_t hz, int iz)
{
    const Ziggurat &z = ziggurat();
    constexpr double kTail = 3.442619855899;
    for (;;) {
        const double x = hz * z.w[iz];
        if (iz == 0) { // the tail beyond r, by Marsaglia's exponential method
            double tx, ty;
            do {
                tx = -std::log(openUniform()) / kTail;
                ty = -std::log(openUniform());
            } while (ty + ty < tx * tx);
            return hz > 0 ? kTail + tx : -kTail - tx;
        }
        if (z.f[iz] + openUniform() * (z.f[iz - 1] - z.f[iz]) < std::exp(-0.5 * x * x))
            return x;
        hz = static_cast<std::int32_t>(next() >> 32);
        iz = hz & 127;
        if (static_cast<std::uint32_t>(std::abs(static_cast<std::int64_t>(hz))) < z.k[iz])
            return hz * z.w[iz];
    }
}

} // namespace radar::sim
