#include "tonegenerator.h"

#include "physics.h"

#include <algorithm>
#include <cmath>

namespace radar::server {

ToneGenerator::ToneGenerator() : m_targets{{5.0, 400.0}, {11.0, 150.0}}, m_rng(1) {}

void ToneGenerator::generate(const RadarConfig &config, const DerivedParams &derived, double offsetM, std::vector<std::int16_t> &codes)
{
    const int samples = config.adc.samples;
    const int div = std::max(1, config.adc.divider);
    const int raw = samples * div;
    m_raw.assign(static_cast<std::size_t>(raw), 0.0f);
    std::normal_distribution<float> noise(0.0f, static_cast<float>(m_noise));
    const double slopeHzPerS = derived.sweepS > 0 ? derived.bandwidthHz / derived.sweepS : 0.0;
    for (const ToneTarget &t : m_targets) {
        double r = t.rangeM - offsetM;
        if (r <= 0)
            continue;
        double f = 2.0 * r * slopeHzPerS / kSpeedOfLight;
        double w = 2.0 * M_PI * f / kAdcRateHz;
        for (int i = 0; i < raw; ++i)
            m_raw[static_cast<std::size_t>(i)] += static_cast<float>(t.amplitude * std::sin(w * i));
    }
    codes.resize(static_cast<std::size_t>(samples));
    for (int s = 0; s < samples; ++s) {
        float sum = 0;
        for (int k = 0; k < div; ++k)
            sum += m_raw[static_cast<std::size_t>(s * div + k)] + noise(m_rng);
        long v = std::lround(sum / static_cast<float>(div));
        codes[static_cast<std::size_t>(s)] = static_cast<std::int16_t>(std::clamp<long>(v, -kAdcFullScaleCode, kAdcFullScaleCode - 1));
    }
}

} // namespace radar::server
