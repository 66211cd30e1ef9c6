#pragma once
// The RLF1 frame block (protocol.md): 64-byte little-endian header, then the payload. Encoding
// and decoding live in core so the server, the clients, recordings and replay share them.

#include "frame.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace radar {

inline constexpr std::size_t kFrameHeaderSize = 64;

// Appends the frame's bytes (header + payload, without the #<d><len> block prefix).
void encodeFrame(const Frame &frame, std::vector<std::uint8_t> &out);
std::vector<std::uint8_t> encodeFrame(const Frame &frame);

// Payload alone, little-endian: the BLOB a recording stores.
std::vector<std::uint8_t> encodePayload(const Frame &frame);
// Fills frame.ifCodes or frame.spectrumDb from a payload BLOB of frame.kind; false and an
// explanation when the size does not fit the kind.
bool decodePayload(std::span<const std::uint8_t> bytes, Frame &frame, std::string &error);

// Decodes a whole frame; on failure returns false and says what was wrong (bad magic, short
// header, count not matching the length, unknown kind). A header larger than 64 bytes is
// accepted and skipped, as the protocol asks of readers.
bool decodeFrame(std::span<const std::uint8_t> bytes, Frame &frame, std::string &error);

} // namespace radar
