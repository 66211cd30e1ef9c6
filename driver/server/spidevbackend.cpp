#include "spidevbackend.h"

#include "orionregisters.h"

namespace radar::server {

SpidevBackend::SpidevBackend(std::unique_ptr<SpiDevice> dds, std::unique_ptr<SpiDevice> adc)
    : m_dds(std::move(dds)), m_adc(std::move(adc))
{
}

bool SpidevBackend::open(std::string &error)
{
    return m_dds->open(error) && m_adc->open(error);
}

bool SpidevBackend::write(std::uint8_t address, std::uint32_t value, std::string &error)
{
    auto tx = orion::encodeWrite({address, value});
    std::uint8_t rx[4] = {};
    return m_dds->transfer(tx, rx, orion::kDdsSpiClockHz, error);
}

bool SpidevBackend::configure(const RadarConfig &config, const DerivedParams &derived, std::string &error)
{
    for (const auto &w : orion::ddsWrites(config, derived)) {
        if (!write(w.address, w.value, error))
            return false;
    }
    m_config = config;
    return true;
}

bool SpidevBackend::acquire(AcquireContext &, std::vector<std::int16_t> &codes, std::string &error)
{
    // Each measurement is a fresh modulation cycle with sampling synchronised to it (thesis 4.3.4).
    if (!write(orion::Restart, 1, error))
        return false;
    std::size_t raw = static_cast<std::size_t>(m_config.adc.samples) * static_cast<std::size_t>(m_config.adc.divider);
    m_tx.assign(raw * 2, 0);
    m_rx.assign(raw * 2, 0);
    if (!m_adc->transfer(m_tx, m_rx, orion::kAdcSpiClockHz, error))
        return false;
    orion::decimate(m_rx, m_config.adc.divider, codes);
    return true;
}

} // namespace radar::server
