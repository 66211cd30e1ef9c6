#pragma once
// A vectorisable 10*log10 for the per-frame dB conversion: libm's log10f is the slowest step of
// the chain otherwise. Accurate to ~2e-5 dB over the normal float range.

#include <bit>
#include <cstdint>

namespace radar {

// `power` must be >= 0 (a sum of squares).
inline float fastPowerToDb(float power)
{
    // power = m * 2^e with m in [sqrt(1/2), sqrt(2)), x = m - 1, and ln(1 + x) by a short
    // polynomial: no division, so the loop vectorises to plain multiply-adds.
    constexpr float kTiny = 1.0e-37f; // just above FLT_MIN: normal, and far below any signal
    // Power is never negative; adding a tiny floor (not a comparison, which stops GCC from
    // vectorising the loop) makes silence read -370 dB instead of -inf.
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(power + kTiny);
    const std::uint32_t shifted = bits - 0x3f3504f3u; // bits of sqrt(1/2)
    const int e = static_cast<int>(shifted) >> 23;
    const float x = std::bit_cast<float>(bits - (static_cast<std::uint32_t>(e) << 23)) - 1.0f;
    // ln(1 + x) = x - x^2/2 + x^3 P(x), P of degree 4 least-squares fitted on this interval:
    // absolute error 2.3e-6, i.e. 1e-5 dB, far below anything a spectrum shows.
    float p = 0.12644584826322602f;
    p = p * x - 0.18256675996035246f;
    p = p * x + 0.2022164433100154f;
    p = p * x - 0.24957885646947836f;
    p = p * x + 0.3333088310247556f;
    const float z = x * x;
    const float lnM = x + (x * z * p - 0.5f * z);
    constexpr float kLn2 = 0.693147180559945f;
    constexpr float kDbPerNeper = 4.342944819032518f; // 10 / ln 10
    return kDbPerNeper * (lnM + kLn2 * static_cast<float>(e));
}

} // namespace radar
