// libFuzzer over the clients' answer reader (driver/wire): any bytes a server may send, cut into
// chunks of any size and read as text or block answers, must give answers within the limits or
// a Malformed result - never a crash, an allocation beyond the limits, or a stalled reader.
#include "answerreader.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

using radar::wire::AnswerKind;
using radar::wire::AnswerReader;

namespace {

// Small limits so that the fuzzer reaches the bounds with short inputs.
constexpr std::size_t kMaxBlock = 300;
constexpr std::size_t kMaxLine = 200;

void check(bool condition)
{
    if (!condition)
        std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (size < 2)
        return 0;
    // The first byte chooses the chunk sizes, the second which answers are blocks.
    const unsigned chunkSeed = data[0];
    unsigned kindBits = data[1];
    data += 2;
    size -= 2;
    AnswerReader reader(kMaxBlock, kMaxLine);
    std::size_t offset = 0, round = 0;
    std::string answer;
    while (offset < size) {
        const std::size_t chunk = std::min<std::size_t>(size - offset, 1 + (chunkSeed * (round + 7)) % 97);
        reader.append(reinterpret_cast<const char *>(data + offset), chunk);
        offset += chunk;
        ++round;
        while (true) {
            const AnswerKind kind = (kindBits & 1u) ? AnswerKind::Block : AnswerKind::Text;
            const auto result = reader.next(kind, answer);
            if (result == AnswerReader::Result::Incomplete)
                break;
            if (result == AnswerReader::Result::Malformed) {
                check(!reader.error().empty());
                check(reader.buffered() == 0);
                reader.clear();
                break;
            }
            kindBits = (kindBits >> 1) | ((kindBits & 1u) << 7);
            if (result == AnswerReader::Result::Block) {
                check(kind == AnswerKind::Block);
                check(answer.size() <= kMaxBlock);
            } else {
                check(answer.size() <= kMaxLine);
                check(answer.find('\n') == std::string::npos);
            }
        }
        // Whatever waits is at most one answer in progress plus the chunk just appended.
        check(reader.buffered() <= kMaxBlock + kMaxLine + 16 + 97);
        (void)reader.cutOffDescription();
    }
    return 0;
}
