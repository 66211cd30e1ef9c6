#pragma once
// Splits the bytes a radar server sends into answers: text lines ending in LF (CR LF accepted)
// and IEEE 488.2 definite-length blocks `#<d><len><bytes>` followed by LF (protocol.md). No
// sockets: a client appends what it received and takes answers out, so the Qt client and the
// sync client share one parser and a fuzzer can drive it.
//
// A server that sends something malformed (a negative, non-digit or oversized block length,
// `#0`, a block not followed by LF, a line without end) gets a Malformed result naming the
// fault. After that the stream cannot be trusted - the next answer might be read as part of
// the block - so the reader stays failed until clear(): the client must drop the connection.
// Nothing is allocated beyond the limits, whatever a block header claims.

#include "answerkind.h"

#include <cstddef>
#include <string>

namespace radar::wire {

class AnswerReader {
public:
    enum class Result { Incomplete, Text, Block, Malformed };

    // The largest frame: a 64-byte header (with room for a larger future one), then the
    // longest payload, a spectrum of 16384 samples padded 16 times (131073 float32 bins).
    static const std::size_t kMaxBlockBytes;
    // Text answers are one-line JSON at most (64 targets, a configuration): 1 MiB is plenty.
    static const std::size_t kMaxLineBytes;

    AnswerReader() = default;
    AnswerReader(std::size_t maxBlockBytes, std::size_t maxLineBytes);

    void append(const char *data, std::size_t size);
    // The next answer of the given kind into `answer` (a line without its LF, or a block's
    // bytes). Incomplete: wait for more bytes. Malformed: see error().
    Result next(AnswerKind kind, std::string &answer);

    const std::string &error() const { return m_error; }
    bool failed() const { return !m_error.empty(); }
    // Bytes received but not yet taken as an answer.
    std::size_t buffered() const { return m_buffer.size() - m_pos; }
    // What a connection closing now would cut off ("a block cut off after 10 of 600 bytes"),
    // empty when no answer was under way.
    std::string cutOffDescription() const;
    void clear();

private:
    Result nextLine(std::string &answer);
    Result nextBlock(std::string &answer);
    Result malformed(std::string why);
    void compact();
    bool headerLength(std::size_t &digits, std::size_t &length, bool &complete);

    std::string m_buffer;
    std::size_t m_pos = 0;      // start of the first answer not yet taken
    std::size_t m_scanned = 0;  // bytes after m_pos already searched for LF (lines stay linear)
    std::string m_error;
    std::size_t m_maxBlock = kMaxBlockBytes;
    std::size_t m_maxLine = kMaxLineBytes;
};

} // namespace radar::wire
