#pragma once
// Register programming of the Orion front end (IGEP Radar Lambda) over SPI.
//
// ASSUMED REGISTER MAP (no hardware manual text is available here; docs/protocol.md repeats it).
// DDS, on its own chip select, takes 32-bit big-endian words: bits 31-24 the register address,
// bits 23-0 the value.
//   0x01 FSTART  start frequency word (F = 6103.515625 Hz * FSTART at RF, thesis eq. 4.1)
//   0x02 STEP    frequency increment word (thesis eq. 4.2)
//   0x03 NINCR   number of increments per ramp, 1-4095
//   0x04 SLOPE   increment duration in 20 ns units, 1-1023 (eq. 4.4)
//   0x05 CONTROL bit 0: pattern (0 saw, 1 triangle); bit 1: run
//   0x06 RESTART writing 1 cancels the running modulation and starts a fresh cycle
// ADC: 16-bit big-endian words clocked at 16 bits per sample (590 ksps -> 9.44 MHz SPI clock),
// the top 4 bits zero and the 12-bit code offset-binary (2048 = mid-scale). The server reads
// SAMP * DIV raw samples right after RESTART and decimates by averaging DIV consecutive ones.

#include "derivedparams.h"
#include "radarconfig.h"

#include <cstdint>
#include <span>
#include <vector>

namespace radar::server::orion {

enum Register : std::uint8_t { Fstart = 0x01, Step = 0x02, Nincr = 0x03, Slope = 0x04, Control = 0x05, Restart = 0x06 };
inline constexpr std::uint32_t kControlTriangle = 1u << 0;
inline constexpr std::uint32_t kControlRun = 1u << 1;
inline constexpr std::uint32_t kAdcSpiClockHz = 590000u * 16u;
inline constexpr std::uint32_t kDdsSpiClockHz = 10000000u;

struct RegisterWrite {
    std::uint8_t address;
    std::uint32_t value; // 24 bits
    bool operator==(const RegisterWrite &) const = default;
};

// The DDS writes for a configuration, in the order they are sent (CONTROL last).
std::vector<RegisterWrite> ddsWrites(const RadarConfig &config, const DerivedParams &derived);
// The 4-byte SPI word of a write.
std::vector<std::uint8_t> encodeWrite(const RegisterWrite &w);
// Raw ADC words (big-endian 16-bit, offset binary) -> decimated signed codes.
void decimate(std::span<const std::uint8_t> raw, int divider, std::vector<std::int16_t> &codes);

} // namespace radar::server::orion
