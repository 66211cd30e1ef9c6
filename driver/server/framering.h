#pragma once
// The ring of recent frames FETCh reads from. Frames are stored encoded, as the block a client
// receives (#<d><len> prefix, RLF1 bytes, LF), and shared by reference, so sending one frame to
// many clients copies nothing. Bounded in entries and in bytes (an acquisition with 16384
// samples and padding 16 is over 0.5 MB): the oldest leave first, so a reader that keeps up
// never misses one. Thread-safe: the processing thread pushes, the network thread reads.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>

namespace radar::server {

using SharedBytes = std::shared_ptr<const std::string>;

struct RingEntry {
    std::uint64_t seq = 0;
    std::uint32_t configId = 0;
    SharedBytes ifBlock;      // response bytes of FETC:IF?
    SharedBytes spectrumBlock; // response bytes of FETC:SPEC?
    SharedBytes targetsLine;  // response line of MEAS:TARG?
    std::size_t bytes() const;
};

class FrameRing {
public:
    // The newest entry is always kept, even when it alone exceeds `byteBudget`.
    explicit FrameRing(std::size_t capacity, std::size_t byteBudget = SIZE_MAX)
        : m_capacity(capacity < 1 ? 1 : capacity), m_byteBudget(byteBudget)
    {
    }
    void push(RingEntry entry);
    // The oldest entry with seq > afterSeq; false when there is none yet.
    bool after(std::uint64_t afterSeq, RingEntry &out) const;
    bool newest(RingEntry &out) const;
    bool bySeq(std::uint64_t seq, RingEntry &out) const;
    std::size_t size() const;
    std::size_t capacity() const { return m_capacity; }
    std::size_t bytes() const;
    std::size_t byteBudget() const { return m_byteBudget; }
    void clear();

private:
    mutable std::mutex m_mutex;
    std::deque<RingEntry> m_entries; // seq increasing
    std::size_t m_capacity;
    std::size_t m_byteBudget;
    std::size_t m_bytes = 0; // of m_entries
};

// "#<d><len>" + bytes + "\n": a definite-length block response.
std::string makeBlock(const std::uint8_t *data, std::size_t size);

} // namespace radar::server
