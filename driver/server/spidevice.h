#pragma once
// A full-duplex SPI device, as Linux spidev offers it: the spidev backend talks to the Orion's
// DDS and ADC through two of these, and tests replace them with a fake that records writes.

#include <cstdint>
#include <span>
#include <string>

namespace radar::server {

class SpiDevice {
public:
    virtual ~SpiDevice() = default;
    virtual bool open(std::string &error) = 0;
    // Clocks tx out and rx in (same length) at speedHz in one chip-select assertion.
    virtual bool transfer(std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx, std::uint32_t speedHz, std::string &error) = 0;
};

// /dev/spidevB.C through the SPI_IOC_MESSAGE ioctl (mode 0, 8 bits per word).
class LinuxSpiDevice : public SpiDevice {
public:
    explicit LinuxSpiDevice(std::string path) : m_path(std::move(path)) {}
    ~LinuxSpiDevice() override;
    bool open(std::string &error) override;
    bool transfer(std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx, std::uint32_t speedHz, std::string &error) override;

private:
    std::string m_path;
    int m_fd = -1;
};

} // namespace radar::server
