#pragma once
// The per-frame inner loops of the IF chain, as free functions so that each is compiled for
// the baseline x86-64 and for x86-64-v3 (AVX2 + FMA), picked at load time (GCC target_clones):
// the chain must cost little more than the FFT itself.

#include <complex>
#include <cstddef>
#include <cstdint>

namespace radar::kernels {

// Sum of the codes (for the DC level).
std::int64_t sum(const std::int16_t *codes, std::size_t n);
// out[i] = (codes[i] - mean) * window[i]
void removeDcAndWindow(const std::int16_t *codes, std::size_t n, float mean, const float *window, float *out);
// power[k] = |x[k]|^2 * scale and db[k] = 10 log10(power[k]) in one pass
void powerAndDb(const std::complex<float> *x, std::size_t n, float scale, float *power, float *db);
// out[k] += |x[k]|^2 * scale
void addPower(const std::complex<float> *x, std::size_t n, float scale, float *out);
// out[k] = 10 log10(power[k])
void powerToDb(const float *power, std::size_t n, float *out);

// out[i] = in[i] + in[i + span] for i in [0, count): one doubling step of the CFAR box sums.
// `out` must not overlap `in` (an in-place update would defeat vectorisation).
void addShifted(const float *in, int count, int span, float *out);
// out[i] = (box[i - before] + box[i + after]) * factor[i] for i in [first, last].
void combineWindows(const float *box, int first, int last, int before, int after, const float *factor, float *out);
// mask[i - lo] = 1 where bin i is a local maximum of power (p[i] > p[i-1], p[i] >= p[i+1])
// and level[i] > threshold[i] (or > thresholdScalar when threshold is null), else 0; for
// i in [lo, hi], which must have neighbours.
// (32-bit flags: byte flags would make the compiler pack 32 bins per step and leave up to 31
// to a scalar tail.)
void peakMask(const float *power, const float *level, const float *threshold, float thresholdScalar, int lo, int hi,
              std::uint32_t *mask);

} // namespace radar::kernels
