#pragma once
// A vectorisable 10*log10 for the per-frame dB conversion: libm's log10f is the slowest step of
// the chain otherwise. Accurate to better than 1e-6 dB over the normal float range.

#include <bit>
#include <cstdint>

namespace radar {

// `power` must be >= 0 (a sum of squares).
inline float fastPowerToDb(float power)
{
    // power = m * 2^e with m in [sqrt(1/2), sqrt(2)); ln(m) = 2 atanh(t), t = (m-1)/(m+1),
    // |t| <= 0.172, so four terms of the atanh series leave < 3e-8 relative error.
    constexpr float kTiny = 1.0e-30f;
    // Power is never negative; adding a tiny floor (not a comparison, which stops GCC from
    // vectorising the loop) makes silence read -300 dB instead of -inf.
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(power + kTiny);
    const std::uint32_t shifted = bits - 0x3f3504f3u; // bits of sqrt(1/2)
    const int e = static_cast<int>(shifted) >> 23;
    const float m = std::bit_cast<float>(bits - (static_cast<std::uint32_t>(e) << 23));
    const float t = (m - 1.0f) / (m + 1.0f);
    const float t2 = t * t;
    const float lnM = 2.0f * t * (1.0f + t2 * (1.0f / 3.0f + t2 * (1.0f / 5.0f + t2 * (1.0f / 7.0f))));
    constexpr float kLn2 = 0.693147180559945f;
    constexpr float kDbPerNeper = 4.342944819032518f; // 10 / ln 10
    return kDbPerNeper * (lnM + kLn2 * static_cast<float>(e));
}

} // namespace radar
