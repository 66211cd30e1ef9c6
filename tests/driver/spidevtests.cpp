// The spidev backend against a fake SPI device that records register writes and plays back
// ADC samples: the register values of the default configuration and the decimation.
#include "orionregisters.h"
#include "spidevbackend.h"

#include "derivedparams.h"
#include "physics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using namespace radar;
using namespace radar::server;

namespace {

struct Transfer {
    std::vector<std::uint8_t> tx;
    std::uint32_t speedHz;
};

// Records every transfer; answers reads with a programmable stream of 12-bit offset-binary codes.
class FakeSpiDevice : public SpiDevice {
public:
    bool open(std::string &error) override
    {
        if (failOpen) {
            error = "no such device";
            return false;
        }
        opened = true;
        return true;
    }
    bool transfer(std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx, std::uint32_t speedHz, std::string &) override
    {
        transfers.push_back({{tx.begin(), tx.end()}, speedHz});
        for (std::size_t i = 0; i + 1 < rx.size(); i += 2) {
            int code = sample ? sample(position++) : 2048;
            rx[i] = static_cast<std::uint8_t>((code >> 8) & 0x0F);
            rx[i + 1] = static_cast<std::uint8_t>(code & 0xFF);
        }
        return true;
    }
    std::vector<orion::RegisterWrite> writes() const
    {
        std::vector<orion::RegisterWrite> out;
        for (const auto &t : transfers) {
            if (t.tx.size() == 4)
                out.push_back({t.tx[0], static_cast<std::uint32_t>(t.tx[1] << 16 | t.tx[2] << 8 | t.tx[3])});
        }
        return out;
    }
    bool failOpen = false;
    bool opened = false;
    std::function<int(std::size_t)> sample;
    std::size_t position = 0;
    std::vector<Transfer> transfers;
};

} // namespace

TEST(Spidev, DefaultConfigurationRegisterValues)
{
    auto dds = std::make_unique<FakeSpiDevice>();
    auto adc = std::make_unique<FakeSpiDevice>();
    FakeSpiDevice *ddsRaw = dds.get();
    SpidevBackend backend(std::move(dds), std::move(adc));
    std::string error;
    ASSERT_TRUE(backend.open(error)) << error;
    RadarConfig config;
    DerivedParams derived = derive(config);
    ASSERT_TRUE(backend.configure(config, derived, error)) << error;
    auto w = ddsRaw->writes();
    ASSERT_EQ(w.size(), 5u);
    // F_start = 6103.515625 Hz * FSTART = 24.000 GHz
    EXPECT_EQ(w[0], (orion::RegisterWrite{orion::Fstart, static_cast<std::uint32_t>(std::lround(24.0e9 / kDdsFrequencyUnitHz))}));
    EXPECT_EQ(w[0].value, 3932160u);
    // STEP = round(250 MHz / (512 * 6103.515625 Hz)) = 80
    EXPECT_EQ(w[1], (orion::RegisterWrite{orion::Step, static_cast<std::uint32_t>(std::lround(250.0e6 / (512 * kDdsFrequencyUnitHz)))}));
    EXPECT_EQ(w[1].value, 80u);
    EXPECT_EQ(w[2], (orion::RegisterWrite{orion::Nincr, 512u}));
    // T = NINCR * 20 ns * SLOPE = 1.31072 ms
    EXPECT_EQ(w[3], (orion::RegisterWrite{orion::Slope, static_cast<std::uint32_t>(std::lround(derived.sweepS / (512 * kSlopeUnitS)))}));
    EXPECT_EQ(w[3].value, 128u);
    EXPECT_EQ(w[4], (orion::RegisterWrite{orion::Control, orion::kControlRun}));
    for (const auto &t : ddsRaw->transfers)
        EXPECT_EQ(t.speedHz, orion::kDdsSpiClockHz);
}

TEST(Spidev, TrianglePatternSetsTheControlBit)
{
    RadarConfig config;
    config.dds.pattern = SweepPattern::Triangle;
    config.dds.bandwidthHz = 125.0e6;
    auto w = orion::ddsWrites(config, derive(config));
    EXPECT_EQ(w[4].value, orion::kControlRun | orion::kControlTriangle);
    EXPECT_EQ(w[1].value, 40u);
    auto bytes = orion::encodeWrite({orion::Fstart, 0x3C0000});
    EXPECT_EQ(bytes, (std::vector<std::uint8_t>{0x01, 0x3C, 0x00, 0x00})) << "address byte then 24-bit big-endian value";
}

TEST(Spidev, AcquisitionRestartsTheSweepAndDecimatesByTheDivider)
{
    auto dds = std::make_unique<FakeSpiDevice>();
    auto adc = std::make_unique<FakeSpiDevice>();
    FakeSpiDevice *ddsRaw = dds.get();
    FakeSpiDevice *adcRaw = adc.get();
    // Raw sample i of group g = i / 8: 2048 + (g % 100 - 50) + (i % 8 - 3), so each group of DIV = 8 averages to
    // (g % 100 - 50) + 0.5 codes above mid-scale.
    adcRaw->sample = [](std::size_t i) { return 2048 + static_cast<int>(i / 8) % 100 - 50 + static_cast<int>(i % 8) - 3; };
    SpidevBackend backend(std::move(dds), std::move(adc));
    std::string error;
    ASSERT_TRUE(backend.open(error));
    RadarConfig config;
    ASSERT_TRUE(backend.configure(config, derive(config), error));
    ddsRaw->transfers.clear();
    std::vector<std::int16_t> codes;
    AcquireContext context;
    ASSERT_TRUE(backend.acquire(context, codes, error)) << error;
    auto w = ddsRaw->writes();
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(w[0], (orion::RegisterWrite{orion::Restart, 1u})) << "each acquisition is a fresh modulation cycle";
    ASSERT_EQ(adcRaw->transfers.size(), 1u);
    EXPECT_EQ(adcRaw->transfers[0].tx.size(), 288u * 8u * 2u) << "SAMP * DIV raw 16-bit samples";
    EXPECT_EQ(adcRaw->transfers[0].speedHz, 590000u * 16u) << "590 ksps at 16 clocks per sample";
    ASSERT_EQ(codes.size(), 288u);
    for (std::size_t s = 0; s < codes.size(); ++s) {
        // Mean of (g % 100 - 50) + (k - 3) over k = 0..7 = g % 100 - 50 + 0.5, rounded away from zero.
        double mean = static_cast<double>(static_cast<int>(s) % 100 - 50) + 0.5;
        EXPECT_EQ(codes[s], static_cast<std::int16_t>(std::lround(mean))) << s;
    }
}

TEST(Spidev, DecimateHandlesTheCodeRangeEdges)
{
    std::vector<std::uint8_t> raw = {0x00, 0x00, 0x0F, 0xFF, 0xF8, 0x00}; // 0, 4095, and top bits ignored: 0x800
    std::vector<std::int16_t> codes;
    orion::decimate(raw, 1, codes);
    EXPECT_EQ(codes, (std::vector<std::int16_t>{-2048, 2047, 0}));
}

TEST(Spidev, OpenFailureIsReported)
{
    auto dds = std::make_unique<FakeSpiDevice>();
    dds->failOpen = true;
    SpidevBackend backend(std::move(dds), std::make_unique<FakeSpiDevice>());
    std::string error;
    EXPECT_FALSE(backend.open(error));
    EXPECT_NE(error.find("no such device"), std::string::npos);
    EXPECT_EQ(backend.model(), "Lambda-SPIDEV");
    EXPECT_FALSE(backend.hasMotion());
}

TEST(Spidev, LinuxDeviceMissingGivesASentence)
{
    LinuxSpiDevice dev("/dev/spidev-does-not-exist");
    std::string error;
    EXPECT_FALSE(dev.open(error));
    EXPECT_NE(error.find("/dev/spidev-does-not-exist"), std::string::npos) << error;
}
