#pragma once
// Backend "spidev": the real Orion front end through Linux spidev (orionregisters.h has the
// register map). configure() programs the DDS; acquire() restarts the modulation and reads
// SAMP * DIV ADC samples at 590 ksps, decimated by DIV. No motion devices (-241).

#include "backend.h"
#include "spidevice.h"

#include <memory>

namespace radar::server {

class SpidevBackend : public Backend {
public:
    SpidevBackend(std::unique_ptr<SpiDevice> dds, std::unique_ptr<SpiDevice> adc);
    std::string model() const override { return "Lambda-SPIDEV"; }
    bool open(std::string &error) override;
    bool configure(const RadarConfig &config, const DerivedParams &derived, std::string &error) override;
    bool acquire(AcquireContext &context, std::vector<std::int16_t> &codes, std::string &error) override;
    bool needsPacing() const override { return false; } // the ADC read itself takes the capture time

private:
    bool write(std::uint8_t address, std::uint32_t value, std::string &error);

    std::unique_ptr<SpiDevice> m_dds;
    std::unique_ptr<SpiDevice> m_adc;
    RadarConfig m_config;
    std::vector<std::uint8_t> m_tx, m_rx;
};

} // namespace radar::server
