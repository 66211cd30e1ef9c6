#include "synthetictone.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace radar::test {

std::vector<std::int16_t> makeCapture(int samples, double sampleRateHz, const std::vector<Tone> &tones,
                                      double noiseSigma, std::mt19937 &rng)
{
    std::normal_distribution<double> noise(0.0, 1.0);
    std::vector<std::int16_t> codes(static_cast<std::size_t>(samples));
    for (int n = 0; n < samples; ++n) {
        double v = 0;
        for (const Tone &t : tones)
            v += t.amplitude * std::cos(2.0 * std::numbers::pi * t.frequencyHz * n / sampleRateHz + t.phase);
        if (noiseSigma > 0)
            v += noiseSigma * noise(rng);
        codes[n] = static_cast<std::int16_t>(std::clamp<long>(std::lround(v), -2048, 2047));
    }
    return codes;
}

double frequencyCrbBins(int samples, double snrLinear)
{
    const double n = samples;
    return std::sqrt(12.0 / (snrLinear * n * (n * n - 1.0))) * n / (2.0 * std::numbers::pi);
}

} // namespace radar::test
