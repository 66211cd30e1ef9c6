#pragma once
// A connection's SCPI error queue: 32 entries, oldest first; on overflow the newest entry is
// replaced by -350 "Queue overflow" (SCPI-99 21.8). Each message is cut to kMaxMessageBytes
// (ending in "..."), so the queue never holds more than about 32 x 255 bytes whatever the input.

#include "scpierror.h"

#include <deque>
#include <string>

namespace radar::protocol {

class ErrorQueue {
public:
    static constexpr std::size_t kCapacity = 32;
    static constexpr std::size_t kMaxMessageBytes = 255;

    void push(int code, std::string message);
    void push(const ScpiError &error) { push(error.code, error.message()); }
    // Pops the oldest entry as `<code>,"<message>"`, or `0,"No error"`.
    std::string popLine();
    std::size_t count() const { return m_entries.size(); }
    void clear() { m_entries.clear(); }
    // The bytes the messages hold (their capacity), at most kCapacity * kMaxMessageBytes.
    std::size_t messageBytes() const;

private:
    struct Entry {
        int code;
        std::string message;
    };
    std::deque<Entry> m_entries;
};

} // namespace radar::protocol
