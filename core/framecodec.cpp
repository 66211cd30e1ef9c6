#include "framecodec.h"

#include <bit>
#include <cstring>

namespace radar {
namespace {

static_assert(std::endian::native == std::endian::little, "the frame codec assumes a little-endian host");

template <typename T>
void put(std::vector<std::uint8_t> &out, T value)
{
    const auto *p = reinterpret_cast<const std::uint8_t *>(&value);
    out.insert(out.end(), p, p + sizeof(T));
}

template <typename T>
T get(const std::uint8_t *p)
{
    T value;
    std::memcpy(&value, p, sizeof(T));
    return value;
}

std::size_t valueSize(FrameKind kind) { return kind == FrameKind::If ? sizeof(std::int16_t) : sizeof(float); }

} // namespace

void encodeFrame(const Frame &f, std::vector<std::uint8_t> &out)
{
    out.reserve(out.size() + kFrameHeaderSize + f.count() * valueSize(f.kind));
    out.insert(out.end(), {'R', 'L', 'F', '1'});
    put<std::uint32_t>(out, kFrameHeaderSize);
    put<std::uint64_t>(out, f.seq);
    put<std::uint64_t>(out, f.tNs);
    put<std::uint32_t>(out, static_cast<std::uint32_t>(f.kind));
    put<std::uint32_t>(out, f.count());
    put<std::uint32_t>(out, f.configId);
    put<float>(out, f.sweeperDeg);
    put<float>(out, f.panDeg);
    put<float>(out, f.tiltDeg);
    put<float>(out, f.pose.x);
    put<float>(out, f.pose.y);
    put<float>(out, f.pose.z);
    put<float>(out, f.pose.headingDeg);
    const std::vector<std::uint8_t> payload = encodePayload(f);
    out.insert(out.end(), payload.begin(), payload.end());
}

std::vector<std::uint8_t> encodeFrame(const Frame &frame)
{
    std::vector<std::uint8_t> out;
    encodeFrame(frame, out);
    return out;
}

std::vector<std::uint8_t> encodePayload(const Frame &f)
{
    std::vector<std::uint8_t> out(f.count() * valueSize(f.kind));
    if (f.kind == FrameKind::If && !f.ifCodes.empty())
        std::memcpy(out.data(), f.ifCodes.data(), out.size());
    else if (f.kind == FrameKind::Spectrum && !f.spectrumDb.empty())
        std::memcpy(out.data(), f.spectrumDb.data(), out.size());
    return out;
}

bool decodePayload(std::span<const std::uint8_t> bytes, Frame &f, std::string &error)
{
    const std::size_t size = valueSize(f.kind);
    if (bytes.size() % size != 0) {
        error = "payload of " + std::to_string(bytes.size()) + " bytes is not a whole number of " +
                std::to_string(size) + "-byte values";
        return false;
    }
    const std::size_t n = bytes.size() / size;
    if (f.kind == FrameKind::If) {
        f.ifCodes.resize(n);
        f.spectrumDb.clear();
        if (n)
            std::memcpy(f.ifCodes.data(), bytes.data(), bytes.size());
    } else {
        f.spectrumDb.resize(n);
        f.ifCodes.clear();
        if (n)
            std::memcpy(f.spectrumDb.data(), bytes.data(), bytes.size());
    }
    return true;
}

bool decodeFrame(std::span<const std::uint8_t> bytes, Frame &f, std::string &error)
{
    if (bytes.size() < kFrameHeaderSize) {
        error = "frame of " + std::to_string(bytes.size()) + " bytes is shorter than the 64-byte header";
        return false;
    }
    if (std::memcmp(bytes.data(), "RLF1", 4) != 0) {
        error = "frame does not start with the magic RLF1";
        return false;
    }
    const auto headerSize = get<std::uint32_t>(bytes.data() + 4);
    if (headerSize < kFrameHeaderSize || headerSize > bytes.size()) {
        error = "frame header size " + std::to_string(headerSize) + " is not between 64 and the frame's " +
                std::to_string(bytes.size()) + " bytes";
        return false;
    }
    const auto kind = get<std::uint32_t>(bytes.data() + 24);
    if (kind > 1) {
        error = "frame kind " + std::to_string(kind) + " is unknown; known: 0 (IF), 1 (SPECTRUM)";
        return false;
    }
    Frame out;
    out.seq = get<std::uint64_t>(bytes.data() + 8);
    out.tNs = get<std::uint64_t>(bytes.data() + 16);
    out.kind = static_cast<FrameKind>(kind);
    const auto count = get<std::uint32_t>(bytes.data() + 28);
    out.configId = get<std::uint32_t>(bytes.data() + 32);
    out.sweeperDeg = get<float>(bytes.data() + 36);
    out.panDeg = get<float>(bytes.data() + 40);
    out.tiltDeg = get<float>(bytes.data() + 44);
    out.pose = {get<float>(bytes.data() + 48), get<float>(bytes.data() + 52), get<float>(bytes.data() + 56),
                get<float>(bytes.data() + 60)};
    const std::size_t payloadBytes = bytes.size() - headerSize;
    if (payloadBytes != static_cast<std::size_t>(count) * valueSize(out.kind)) {
        error = "frame count " + std::to_string(count) + " does not match its " + std::to_string(payloadBytes) +
                "-byte payload";
        return false;
    }
    if (!decodePayload(bytes.subspan(headerSize), out, error))
        return false;
    f = std::move(out);
    return true;
}

} // namespace radar
