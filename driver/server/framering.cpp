#include "framering.h"

#include <algorithm>

namespace radar::server {

std::size_t RingEntry::bytes() const
{
    std::size_t n = 0;
    for (const SharedBytes *b : {&ifBlock, &spectrumBlock, &targetsLine}) {
        if (*b)
            n += (*b)->size();
    }
    return n;
}

void FrameRing::push(RingEntry entry)
{
    std::deque<RingEntry> evicted; // freed after the lock: readers never wait for that
    {
        std::lock_guard lock(m_mutex);
        m_bytes += entry.bytes();
        m_entries.push_back(std::move(entry));
        while (m_entries.size() > m_capacity || (m_bytes > m_byteBudget && m_entries.size() > 1)) {
            m_bytes -= m_entries.front().bytes();
            evicted.push_back(std::move(m_entries.front()));
            m_entries.pop_front();
        }
    }
}

bool FrameRing::after(std::uint64_t afterSeq, RingEntry &out) const
{
    std::lock_guard lock(m_mutex);
    auto it = std::upper_bound(m_entries.begin(), m_entries.end(), afterSeq,
                               [](std::uint64_t s, const RingEntry &e) { return s < e.seq; });
    if (it == m_entries.end())
        return false;
    out = *it;
    return true;
}

bool FrameRing::newest(RingEntry &out) const
{
    std::lock_guard lock(m_mutex);
    if (m_entries.empty())
        return false;
    out = m_entries.back();
    return true;
}

bool FrameRing::bySeq(std::uint64_t seq, RingEntry &out) const
{
    std::lock_guard lock(m_mutex);
    auto it = std::lower_bound(m_entries.begin(), m_entries.end(), seq, [](const RingEntry &e, std::uint64_t s) { return e.seq < s; });
    if (it == m_entries.end() || it->seq != seq)
        return false;
    out = *it;
    return true;
}

std::size_t FrameRing::size() const
{
    std::lock_guard lock(m_mutex);
    return m_entries.size();
}

std::size_t FrameRing::bytes() const
{
    std::lock_guard lock(m_mutex);
    return m_bytes;
}

void FrameRing::clear()
{
    std::lock_guard lock(m_mutex);
    m_entries.clear();
    m_bytes = 0;
}

std::string makeBlock(const std::uint8_t *data, std::size_t size)
{
    std::string len = std::to_string(size);
    std::string out;
    out.reserve(size + len.size() + 3);
    out += '#';
    out += static_cast<char>('0' + len.size());
    out += len;
    out.append(reinterpret_cast<const char *>(data), size);
    out += '\n';
    return out;
}

} // namespace radar::server
