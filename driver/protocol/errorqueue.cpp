#include "errorqueue.h"

namespace radar::protocol {

void ErrorQueue::push(int code, std::string message)
{
    if (m_entries.size() >= kCapacity) {
        m_entries.back() = {code::QueueOverflow, std::string(standardMessage(code::QueueOverflow))};
        return;
    }
    m_entries.push_back({code, std::move(message)});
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
