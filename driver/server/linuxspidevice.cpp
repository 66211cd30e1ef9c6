#include "spidevice.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <linux/spi/spidev.h>
#include <sys/ioctl.h>
#include <unistd.h>

namespace radar::server {

LinuxSpiDevice::~LinuxSpiDevice()
{
    if (m_fd >= 0)
        ::close(m_fd);
}

bool LinuxSpiDevice::open(std::string &error)
{
    m_fd = ::open(m_path.c_str(), O_RDWR | O_CLOEXEC);
    if (m_fd < 0) {
        error = "cannot open SPI device " + m_path + ": " + std::strerror(errno);
        return false;
    }
    std::uint8_t mode = SPI_MODE_0;
    std::uint8_t bits = 8;
    if (ioctl(m_fd, SPI_IOC_WR_MODE, &mode) < 0 || ioctl(m_fd, SPI_IOC_WR_BITS_PER_WORD, &bits) < 0) {
        error = "cannot set SPI mode on " + m_path + ": " + std::strerror(errno);
        ::close(m_fd);
        m_fd = -1;
        return false;
    }
    return true;
}

bool LinuxSpiDevice::transfer(std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx, std::uint32_t speedHz, std::string &error)
{
    if (m_fd < 0) {
        error = "SPI device " + m_path + " is not open";
        return false;
    }
    // spidev limits one transfer to its buffer size (4096 bytes by default): split long reads.
    constexpr std::size_t kChunk = 4096;
    for (std::size_t off = 0; off < tx.size(); off += kChunk) {
        spi_ioc_transfer t;
        std::memset(&t, 0, sizeof t);
        std::size_t n = std::min(kChunk, tx.size() - off);
        t.tx_buf = reinterpret_cast<std::uintptr_t>(tx.data() + off);
        t.rx_buf = rx.size() >= off + n ? reinterpret_cast<std::uintptr_t>(rx.data() + off) : 0;
        t.len = static_cast<std::uint32_t>(n);
        t.speed_hz = speedHz;
        t.bits_per_word = 8;
        t.cs_change = off + n < tx.size() ? 0 : 0;
        if (ioctl(m_fd, SPI_IOC_MESSAGE(1), &t) < 0) {
            error = "SPI transfer on " + m_path + " failed: " + std::strerror(errno);
            return false;
        }
    }
    return true;
}

} // namespace radar::server
