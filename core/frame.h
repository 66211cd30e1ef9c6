#pragma once
// One radar frame as the protocol's frame block carries it (protocol.md, "Frame block"):
// the header fields plus either IF ADC codes or a dB spectrum.

#include <cstdint>
#include <limits>
#include <vector>

namespace radar {

enum class FrameKind : std::uint32_t { If = 0, Spectrum = 1 };

struct Pose {
    float x = std::numeric_limits<float>::quiet_NaN();
    float y = std::numeric_limits<float>::quiet_NaN();
    float z = std::numeric_limits<float>::quiet_NaN();
    float headingDeg = std::numeric_limits<float>::quiet_NaN();
    bool known() const { return x == x && y == y && headingDeg == headingDeg; }
};

struct Frame {
    std::uint64_t seq = 0;
    std::uint64_t tNs = 0;         // acquisition start, ns since the Unix epoch
    FrameKind kind = FrameKind::If;
    std::uint32_t configId = 0;
    float sweeperDeg = 0.0f;
    float panDeg = 0.0f;
    float tiltDeg = 0.0f;
    Pose pose;
    std::vector<std::int16_t> ifCodes;  // kind If
    std::vector<float> spectrumDb;      // kind Spectrum, bin i at range i * bin_m

    std::uint32_t count() const
    {
        return static_cast<std::uint32_t>(kind == FrameKind::If ? ifCodes.size() : spectrumDb.size());
    }
};

} // namespace radar
