#pragma once
// Physical and hardware constants of the IGEP Radar Lambda (thesis chapter 4, protocol.md).

#include <cstdint>

namespace radar {

inline constexpr double kSpeedOfLight = 299792458.0;          // m/s
// DDS register units: 50 MHz reference / 2^13 (thesis eqs. 4.1, 4.2).
inline constexpr double kDdsFrequencyUnitHz = 50.0e6 / 8192.0; // 6103.515625 Hz
inline constexpr double kSlopeUnitS = 20.0e-9;                 // T_base = 20 ns * SLOPE (eq. 4.4)
inline constexpr double kBandLowHz = 24.000e9;                 // ISM band the sweep must stay in
inline constexpr double kBandHighHz = 24.250e9;
inline constexpr double kAdcRateHz = 590000.0;                 // raw ADC rate before decimation
inline constexpr int kAdcBits = 12;
inline constexpr int kAdcFullScaleCode = 2048;                 // signed codes span -2048..2047
inline constexpr int kCaptureBufferSamples = 16384;            // raw samples per capture
inline constexpr double kIfLowEdgeHz = 1000.0;                 // IF band-pass edges (thesis 6.1.2)
inline constexpr double kIfHighEdgeHz = 32000.0;
inline constexpr double kAgcRangeDb = 40.0;
// Time the module spends between captures (DDS restart, SPI turnaround): with the default
// 3.905 ms capture it gives the module's ~250 acquisitions/s.
inline constexpr double kAcquisitionOverheadS = 95.0e-6;
// DDS flyback after each ramp: the IF is invalid until the echo of the farthest measurable
// target has arrived from the new ramp, plus this (thesis 3.4.1).
inline constexpr double kRampFlybackS = 20.0e-6;

} // namespace radar
