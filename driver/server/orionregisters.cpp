#include "orionregisters.h"

#include "physics.h"

#include <cmath>

namespace radar::server::orion {

std::vector<RegisterWrite> ddsWrites(const RadarConfig &config, const DerivedParams &derived)
{
    std::uint32_t control = kControlRun | (config.dds.pattern == SweepPattern::Triangle ? kControlTriangle : 0u);
    return {
        {Fstart, static_cast<std::uint32_t>(config.dds.fstart) & 0xFFFFFFu},
        {Step, static_cast<std::uint32_t>(derived.step) & 0xFFFFFFu},
        {Nincr, static_cast<std::uint32_t>(config.dds.nincr) & 0xFFFu},
        {Slope, static_cast<std::uint32_t>(config.dds.slope) & 0x3FFu},
        {Control, control},
    };
}

std::vector<std::uint8_t> encodeWrite(const RegisterWrite &w)
{
    return {w.address, static_cast<std::uint8_t>(w.value >> 16), static_cast<std::uint8_t>(w.value >> 8), static_cast<std::uint8_t>(w.value)};
}

void decimate(std::span<const std::uint8_t> raw, int divider, std::vector<std::int16_t> &codes)
{
    const std::size_t div = divider < 1 ? 1u : static_cast<std::size_t>(divider);
    const std::size_t words = raw.size() / 2;
    const std::size_t samples = words / div;
    codes.resize(samples);
    for (std::size_t s = 0; s < samples; ++s) {
        long sum = 0;
        for (std::size_t k = 0; k < div; ++k) {
            std::size_t w = (s * div + k) * 2;
            int code = ((raw[w] << 8) | raw[w + 1]) & 0x0FFF;
            sum += code - kAdcFullScaleCode;
        }
        // Round half away from zero so the average of symmetric codes stays symmetric.
        double mean = static_cast<double>(sum) / static_cast<double>(div);
        codes[s] = static_cast<std::int16_t>(std::lround(mean));
    }
}

} // namespace radar::server::orion
