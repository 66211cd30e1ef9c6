#include "answerreader.h"

#include "framecodec.h"
#include "physics.h"
#include "validation.h"

#include <algorithm>

namespace radar::wire {

namespace {
constexpr std::size_t kHeaderRoom = 4096;
constexpr std::size_t kMaxSpectrumBins =
    static_cast<std::size_t>(kCaptureBufferSamples) * static_cast<std::size_t>(ConfigLimits::paddingMax) / 2 + 1;

std::string printable(const std::string &bytes)
{
    std::string out;
    for (unsigned char c : bytes)
        out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
    return out;
}
} // namespace

const std::size_t AnswerReader::kMaxBlockBytes = kFrameHeaderSize + kHeaderRoom + 4 * kMaxSpectrumBins;
const std::size_t AnswerReader::kMaxLineBytes = 1024 * 1024;

AnswerReader::AnswerReader(std::size_t maxBlockBytes, std::size_t maxLineBytes) : m_maxBlock(maxBlockBytes), m_maxLine(maxLineBytes) {}

void AnswerReader::append(const char *data, std::size_t size)
{
    if (failed())
        return; // nothing after a fault can be trusted; do not keep it either
    compact();
    m_buffer.append(data, size);
}

void AnswerReader::clear()
{
    m_buffer.clear();
    m_pos = 0;
    m_scanned = 0;
    m_error.clear();
}

// Taken answers are dropped once they are most of the buffer, so appending stays linear.
void AnswerReader::compact()
{
    if (m_pos > 0 && m_pos * 2 >= m_buffer.size()) {
        m_buffer.erase(0, m_pos);
        m_pos = 0;
    }
}

AnswerReader::Result AnswerReader::malformed(std::string why)
{
    m_error = std::move(why);
    m_buffer.clear();
    m_pos = 0;
    m_scanned = 0;
    return Result::Malformed;
}

AnswerReader::Result AnswerReader::next(AnswerKind kind, std::string &answer)
{
    if (failed())
        return Result::Malformed;
    if (buffered() == 0)
        return Result::Incomplete;
    if (kind == AnswerKind::Block && m_buffer[m_pos] == '#')
        return nextBlock(answer);
    return nextLine(answer);
}

AnswerReader::Result AnswerReader::nextLine(std::string &answer)
{
    const std::size_t from = m_pos + m_scanned;
    const std::size_t lf = m_buffer.find('\n', from);
    if (lf == std::string::npos) {
        m_scanned = buffered();
        if (m_scanned > m_maxLine)
            return malformed("the server sent an answer line longer than " + std::to_string(m_maxLine) +
                             " bytes without LF (" + printable(m_buffer.substr(m_pos, 40)) + "...)");
        return Result::Incomplete;
    }
    std::size_t end = lf;
    if (end > m_pos && m_buffer[end - 1] == '\r')
        --end;
    if (end - m_pos > m_maxLine)
        return malformed("the server sent an answer line of " + std::to_string(end - m_pos) + " bytes; at most " +
                         std::to_string(m_maxLine) + " are allowed");
    answer.assign(m_buffer, m_pos, end - m_pos);
    m_pos = lf + 1;
    m_scanned = 0;
    return Result::Text;
}

// Reads `#<d><len>` as far as it has arrived; false (with m_error set) when it is malformed.
bool AnswerReader::headerLength(std::size_t &digits, std::size_t &length, bool &complete)
{
    complete = false;
    if (buffered() < 2)
        return true;
    const char d = m_buffer[m_pos + 1];
    if (d == '0') {
        malformed("the server sent an indefinite-length block (#0); only definite-length blocks "
                  "#<1-9><length><bytes> are allowed");
        return false;
    }
    if (d < '1' || d > '9') {
        malformed("the server sent a malformed block header \"#" + printable(std::string(1, d)) +
                  "\"; a block starts with # and one digit 1-9 that counts its length digits");
        return false;
    }
    digits = static_cast<std::size_t>(d - '0');
    const std::size_t have = std::min(digits, buffered() - 2);
    length = 0;
    for (std::size_t i = 0; i < have; ++i) {
        const char c = m_buffer[m_pos + 2 + i];
        if (c < '0' || c > '9') {
            malformed("the server sent a block length \"" + printable(m_buffer.substr(m_pos + 2, have)) +
                      "\" that is not a decimal number");
            return false;
        }
        length = length * 10 + static_cast<std::size_t>(c - '0'); // at most 9 digits: no overflow
    }
    if (have < digits)
        return true;
    if (length > m_maxBlock) {
        malformed("the server sent a block of " + std::to_string(length) + " bytes; no answer is larger than " +
                  std::to_string(m_maxBlock) + " bytes");
        return false;
    }
    complete = true;
    return true;
}

AnswerReader::Result AnswerReader::nextBlock(std::string &answer)
{
    std::size_t digits = 0, length = 0;
    bool complete = false;
    if (!headerLength(digits, length, complete))
        return Result::Malformed;
    if (!complete)
        return Result::Incomplete;
    const std::size_t data = m_pos + 2 + digits;
    if (m_buffer.size() < data + length + 1)
        return Result::Incomplete;
    std::size_t next = data + length;
    if (m_buffer[next] == '\r') { // CR LF after a block, as after a line
        if (m_buffer.size() < next + 2)
            return Result::Incomplete;
        ++next;
    }
    if (m_buffer[next] != '\n')
        return malformed("the server's block of " + std::to_string(length) +
                         " bytes is not followed by LF; its length does not match its data");
    answer.assign(m_buffer, data, length);
    m_pos = next + 1;
    m_scanned = 0;
    return Result::Block;
}

std::string AnswerReader::cutOffDescription() const
{
    if (buffered() == 0)
        return {};
    if (m_buffer[m_pos] == '#' && buffered() >= 2 && m_buffer[m_pos + 1] >= '1' && m_buffer[m_pos + 1] <= '9') {
        const std::size_t digits = static_cast<std::size_t>(m_buffer[m_pos + 1] - '0');
        if (buffered() >= 2 + digits) {
            const std::string len = m_buffer.substr(m_pos + 2, digits);
            return "a block cut off after " + std::to_string(buffered() - 2 - digits) + " of " + len + " bytes";
        }
        return "a block cut off in its header";
    }
    return "an answer line cut off after " + std::to_string(buffered()) + " bytes";
}

} // namespace radar::wire
