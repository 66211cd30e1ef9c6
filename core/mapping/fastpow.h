#pragma once
// Fast log2 / exp2 for the per-cell update p * upd^w (eq. 5.6), which runs tens of millions of
// times per second: std::pow costs more than the rest of the update together. Relative error
// below 1e-7 over the range the update uses (upd in (0, 8], w in [0, 1]).

#include <bit>
#include <cmath>
#include <cstdint>

namespace radar::mapping {

// log2(x) for finite x > 0 (normal numbers).
inline double fastLog2(double x)
{
    std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
    int e = static_cast<int>((bits >> 52) & 0x7ff) - 1023;
    bits = (bits & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL; // mantissa m in [1, 2)
    double m = std::bit_cast<double>(bits);
    if (m > 1.4142135623730951) { // centre on 1 so that t stays below 0.172
        m *= 0.5;
        ++e;
    }
    const double t = (m - 1.0) / (m + 1.0), t2 = t * t;
    // ln(m) = 2 atanh(t) = 2 (t + t^3/3 + t^5/5 + t^7/7 + t^9/9)
    const double s = t * (2.0 + t2 * (2.0 / 3 + t2 * (2.0 / 5 + t2 * (2.0 / 7 + t2 * (2.0 / 9)))));
    return e + s * 1.4426950408889634;
}

// 2^y for |y| < 1000.
inline double fastExp2(double y)
{
    const double n = std::nearbyint(y);
    const double f = (y - n) * 0.6931471805599453; // |f| <= ln2 / 2
    // e^f, Taylor to f^8: error below 4e-9 for |f| <= 0.347
    const double p = 1.0 + f * (1.0 + f * (1.0 / 2 + f * (1.0 / 6 + f * (1.0 / 24 + f * (1.0 / 120 + f * (1.0 / 720
                     + f * (1.0 / 5040 + f * (1.0 / 40320))))))));
    const std::uint64_t scale = static_cast<std::uint64_t>(static_cast<std::int64_t>(n) + 1023) << 52;
    return p * std::bit_cast<double>(scale);
}

// x^w for x > 0.
inline double fastPow(double x, double w) { return fastExp2(w * fastLog2(x)); }

} // namespace radar::mapping

namespace radar::mapping {

// Single-precision, branch-free versions for the engine's batched update loop (written so the
// compiler can vectorise it): relative error of fastPowF below 2e-6 for x in (0, 8], w in [0, 1].
inline float fastLog2F(float x)
{
    // Exponent and mantissa split around sqrt(1/2) with integer arithmetic (no branch), so
    // that m lies in [sqrt(1/2), sqrt(2)) and t below 0.172.
    const std::int32_t i = std::bit_cast<std::int32_t>(x);
    const std::int32_t e = (i - 0x3f3504f3) >> 23;
    const float m = std::bit_cast<float>(i - static_cast<std::int32_t>(static_cast<std::uint32_t>(e) << 23));
    const float t = (m - 1.0f) / (m + 1.0f), t2 = t * t;
    // 2/ln2 (t + t^3/3 + t^5/5 + t^7/7)
    const float s = t * (2.88539008f + t2 * (0.961796694f + t2 * (0.577078016f + t2 * 0.412198583f)));
    return static_cast<float>(e) + s;
}

inline float fastExp2F(float y)
{
    // Round to nearest by the 1.5 * 2^23 trick (valid for |y| < 2^22), no branch.
    const float r = (y + 12582912.0f) - 12582912.0f;
    const float f = (y - r) * 0.693147181f; // |f| <= ln2 / 2
    const float f2 = f * f;
    // e^f to f^6, evaluated in pairs (Estrin) to shorten the dependency chain.
    const float a = 1.0f + f, b = 0.5f + f * (1.0f / 6), c = (1.0f / 24) + f * (1.0f / 120), d = 1.0f / 720;
    const float p = a + f2 * (b + f2 * (c + f2 * d));
    const std::int32_t n = static_cast<std::int32_t>(r);
    return p * std::bit_cast<float>(static_cast<std::int32_t>(static_cast<std::uint32_t>(n + 127) << 23));
}

inline float fastPowF(float x, float w) { return fastExp2F(w * fastLog2F(x)); }

} // namespace radar::mapping
