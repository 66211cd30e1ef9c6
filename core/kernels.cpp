#include "kernels.h"

#include "fastmath.h"

namespace radar::kernels {

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define RADAR_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define RADAR_CLONES
#endif

RADAR_CLONES std::int64_t sum(const std::int16_t *codes, std::size_t n)
{
    std::int32_t total = 0; // 16384 codes of at most 2^15 fit in 32 bits
    for (std::size_t i = 0; i < n; ++i)
        total += codes[i];
    return total;
}

RADAR_CLONES void removeDcAndWindow(const std::int16_t *codes, std::size_t n, float mean, const float *window, float *out)
{
    for (std::size_t i = 0; i < n; ++i)
        out[i] = (static_cast<float>(codes[i]) - mean) * window[i];
}

RADAR_CLONES void powerAndDb(const std::complex<float> *x, std::size_t n, float scale, float *power, float *db)
{
    const float *xf = reinterpret_cast<const float *>(x);
    for (std::size_t k = 0; k < n; ++k) {
        const float p = (xf[2 * k] * xf[2 * k] + xf[2 * k + 1] * xf[2 * k + 1]) * scale;
        power[k] = p;
        db[k] = fastPowerToDb(p);
    }
}

RADAR_CLONES void addPower(const std::complex<float> *x, std::size_t n, float scale, float *out)
{
    const float *xf = reinterpret_cast<const float *>(x);
    for (std::size_t k = 0; k < n; ++k)
        out[k] += (xf[2 * k] * xf[2 * k] + xf[2 * k + 1] * xf[2 * k + 1]) * scale;
}

RADAR_CLONES void powerToDb(const float *power, std::size_t n, float *out)
{
    for (std::size_t k = 0; k < n; ++k)
        out[k] = fastPowerToDb(power[k]);
}

RADAR_CLONES void addShifted(const float *__restrict in, int count, int span, float *__restrict out)
{
    const float *ahead = in + span;
    for (int i = 0; i < count; ++i)
        out[i] = in[i] + ahead[i];
}

RADAR_CLONES void combineWindows(const float *box, int first, int last, int before, int after, const float *factor,
                                 float *out)
{
    for (int i = first; i <= last; ++i)
        out[i] = (box[i - before] + box[i + after]) * factor[i];
}

RADAR_CLONES void peakMask(const float *power, const float *level, const float *threshold, float thresholdScalar,
                           int lo, int hi, std::uint32_t *mask)
{
    if (threshold) {
        for (int i = lo; i <= hi; ++i)
            mask[i - lo] = static_cast<std::uint32_t>((level[i] > threshold[i]) & (power[i] > power[i - 1]) & (power[i] >= power[i + 1]));
    } else {
        for (int i = lo; i <= hi; ++i)
            mask[i - lo] = static_cast<std::uint32_t>((level[i] > thresholdScalar) & (power[i] > power[i - 1]) & (power[i] >= power[i + 1]));
    }
}

} // namespace radar::kernels
