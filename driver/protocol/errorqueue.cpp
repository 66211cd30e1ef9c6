#include "errorqueue.h"

namespace radar::protocol {

void ErrorQueue::push(int code, std::string message)
{
    if (m_entries.size() >= kCapacity) {
        m_entries.back() = {code::QueueOverflow, std::string(standardMessage(code::QueueOverflow))};
        return;
    }
    if (message.size() > kMaxMessageBytes)
        message = excerpt(message, kMaxMessageBytes); // a fresh string: the long one's memory goes
    m_entries.push_back({code, std::move(message)});
}

std::size_t ErrorQueue::messageBytes() const
{
    std::size_t bytes = 0;
    for (const Entry &e : m_entries)
        bytes += e.message.capacity();
    return bytes;
}

std::string ErrorQueue::popLine()
{
    if (m_entries.empty())
        return formatErrorLine(0, standardMessage(0));
    Entry e = std::move(m_entries.front());
    m_entries.pop_front();
    return formatErrorLine(e.code, e.message);
}

} // namespace radar::protocol
