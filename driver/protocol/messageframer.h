#pragma once
// Splits a connection's byte stream into program messages: one line ending in LF (CR LF
// accepted), where an IEEE 488.2 definite-length block `#<d><len><bytes>` may carry any bytes,
// LF included. Enforces the size limits of protocol.md: 64 KiB per message, 4 MiB for a
// message starting with SIMulation:SCENe; a longer one is discarded whole and reported as an
// overrun, and the stream carries on with the next message.

#include <cstddef>
#include <string>
#include <string_view>

namespace radar::protocol {

struct FramedMessage {
    std::string text;     // without the LF (and CR)
    bool overrun = false; // the message was too long and was discarded; text is empty
};

class MessageFramer {
public:
    static constexpr std::size_t kMaxMessage = 64 * 1024;
    static constexpr std::size_t kMaxSceneMessage = 4 * 1024 * 1024;

    explicit MessageFramer(std::size_t maxMessage = kMaxMessage, std::size_t maxSceneMessage = kMaxSceneMessage);

    // Consumes bytes from `data` until one message is complete (returns true and fills `out`)
    // or `data` is used up (returns false; the partial message is kept). `used` says how many
    // bytes were consumed.
    bool next(std::string_view data, std::size_t &used, FramedMessage &out);

    std::size_t pendingBytes() const { return m_message.size(); }

private:
    enum class State { Normal, Quote, BlockDigits, BlockLength, BlockData };
    // Where the scan of the message's first header stands: it decides the limit once.
    enum class Header { Leading, First, Second, Decided };
    static constexpr std::size_t kMaxMnemonic = 32;
    void step(char c);
    void scanHeader(char c);
    void decideHeader(bool scene);
    std::size_t limit() const { return m_scene ? m_maxScene : m_maxMessage; }
    void beginDiscard();
    void reset();
    void appendBlockData(std::string_view data, std::size_t &used);

    std::size_t m_maxMessage;
    std::size_t m_maxScene;
    std::string m_message;
    State m_state = State::Normal;
    char m_quote = 0;
    int m_digitsLeft = 0;
    std::size_t m_blockLength = 0;
    std::size_t m_blockLeft = 0;
    std::size_t m_size = 0;   // bytes of the current message seen, kept or not
    bool m_discarding = false;
    bool m_followBlocks = true; // while discarding: still skip block data (false: to the next LF)
    Header m_header = Header::Leading;
    std::string m_first;  // the first header's mnemonics while they arrive (at most kMaxMnemonic)
    std::string m_second;
    bool m_scene = false; // the message starts with SIMulation:SCENe (decided once)
};

} // namespace radar::protocol
