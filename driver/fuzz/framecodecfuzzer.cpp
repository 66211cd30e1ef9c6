// libFuzzer target: arbitrary bytes as an RLF1 frame block (from the wire or a recording).
// Decoding must refuse what does not fit, with a reason, and never read past the bytes; what
// decodes must encode back to a frame that decodes to the same values.

#include "framecodec.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <span>
#include <string>
#include <vector>

namespace {

[[noreturn]] void finding(const char *what)
{
    std::fprintf(stderr, "framecodec_fuzzer: %s\n", what);
    std::abort();
}

// Field by field; floats compared by their bits so NaN poses count as equal.
bool sameBits(float a, float b)
{
    return std::memcmp(&a, &b, sizeof a) == 0;
}

bool sameFrame(const radar::Frame &a, const radar::Frame &b)
{
    if (a.seq != b.seq || a.tNs != b.tNs || a.kind != b.kind || a.configId != b.configId || a.ifCodes != b.ifCodes)
        return false;
    if (!sameBits(a.sweeperDeg, b.sweeperDeg) || !sameBits(a.panDeg, b.panDeg) || !sameBits(a.tiltDeg, b.tiltDeg))
        return false;
    if (!sameBits(a.pose.x, b.pose.x) || !sameBits(a.pose.y, b.pose.y) || !sameBits(a.pose.z, b.pose.z)
        || !sameBits(a.pose.headingDeg, b.pose.headingDeg))
        return false;
    if (a.spectrumDb.size() != b.spectrumDb.size())
        return false;
    for (std::size_t i = 0; i < a.spectrumDb.size(); ++i) {
        if (!sameBits(a.spectrumDb[i], b.spectrumDb[i]))
            return false;
    }
    return true;
}

void checkWholeFrame(std::span<const std::uint8_t> bytes)
{
    radar::Frame frame;
    std::string error;
    if (!radar::decodeFrame(bytes, frame, error)) {
        if (error.empty())
            finding("a frame was refused without a reason");
        return;
    }
    radar::Frame again;
    std::vector<std::uint8_t> encoded = radar::encodeFrame(frame);
    if (!radar::decodeFrame(encoded, again, error) || !sameFrame(frame, again))
        finding("a decoded frame does not survive encodeFrame/decodeFrame");
}

// The first byte picks the kind, the rest is a recording's payload BLOB.
void checkPayload(std::span<const std::uint8_t> bytes)
{
    if (bytes.empty())
        return;
    radar::Frame frame;
    frame.kind = (bytes[0] & 1) ? radar::FrameKind::Spectrum : radar::FrameKind::If;
    std::string error;
    if (!radar::decodePayload(bytes.subspan(1), frame, error)) {
        if (error.empty())
            finding("a payload was refused without a reason");
        return;
    }
    radar::Frame again;
    again.kind = frame.kind;
    if (!radar::decodePayload(radar::encodePayload(frame), again, error) || !sameFrame(frame, again))
        finding("a decoded payload does not survive encodePayload/decodePayload");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    std::span<const std::uint8_t> bytes(data, size);
    checkWholeFrame(bytes);
    checkPayload(bytes);
    return 0;
}
