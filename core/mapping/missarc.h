#pragma once
// The directions a cell was missed from (the focused algorithm, docs/mapping.md, "Focused",
// step 5, "Misses before the first echo"). A miss says only that no surface there faced the
// sensor (a surface answers by its specular lobe, thesis 6.2.2); once an echo gives a cell a
// normal, later misses weigh by the angle between that normal and the direction to the sensor.
// The misses that came before had no normal to be weighed by, so the cell keeps the sectors of
// directions they came from, and its first echo keeps only the share of them that could have
// seen a surface facing that echo's direction.
//
// Packed into 12 spare bits of the scanned layer (bits 0 and 1 are the focused mapper's seen
// flags, 2 its flag of a miss near the boresight, 3 stays free): bit 4 + k is set when a miss came from (the cell's direction to
// the sensor in) [30 k, 30 k + 30) deg. One OR per carved cell: the carve is the mapper's
// hottest loop.

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace radar::mapping {

constexpr int kMissSectors = 12;
constexpr double kMissSectorDeg = 360.0 / kMissSectors;
constexpr int kMissSectorShift = 4;
constexpr std::uint16_t kMissCoreBit = 4; // bit 2: a miss came within focusFlankMissDeg of the boresight
constexpr std::uint16_t kMissSectorMask = static_cast<std::uint16_t>(((1u << kMissSectors) - 1) << kMissSectorShift);

// The sector of a direction in radians (any value, wrapped).
inline int missSector(double rad)
{
    const double turns = rad / 6.283185307179586;
    const int k = static_cast<int>(std::floor((turns - std::floor(turns)) * kMissSectors));
    return k >= kMissSectors ? kMissSectors - 1 : k;
}

inline std::uint16_t missSectorBit(int sector) { return static_cast<std::uint16_t>(1u << (kMissSectorShift + sector)); }

// Degrees from direction `rad` to the nearest edge of a sector a miss came from (0 inside one;
// -1 when no miss is recorded). The edge, not the centre: the miss may have come from anywhere
// in its sector, so the nearest the sector allows is what is assumed.
inline double missSectorDistanceDeg(std::uint16_t bits, double rad)
{
    if (!(bits & kMissSectorMask))
        return -1;
    double deg = rad * 57.29577951308232;
    deg -= 360.0 * std::floor(deg / 360.0);
    double best = 360;
    for (int k = 0; k < kMissSectors; ++k) {
        if (!(bits & missSectorBit(k)))
            continue;
        const double lo = k * kMissSectorDeg, hi = lo + kMissSectorDeg;
        if (deg >= lo && deg < hi)
            return 0;
        for (double edge : {lo, hi}) {
            const double d = std::abs(deg - edge);
            best = std::min(best, std::min(d, 360.0 - d));
        }
    }
    return best;
}

} // namespace radar::mapping
