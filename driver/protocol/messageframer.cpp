#include "messageframer.h"

#include "scpitoken.h"

#include <cctype>

namespace radar::protocol {

MessageFramer::MessageFramer(std::size_t maxMessage, std::size_t maxSceneMessage)
    : m_maxMessage(maxMessage), m_maxScene(maxSceneMessage)
{
}

std::size_t MessageFramer::limit() const
{
    return startsWithSceneHeader() ? m_maxScene : m_maxMessage;
}

bool MessageFramer::startsWithSceneHeader() const
{
    // The first header of the message, e.g. ":SIM:SCEN" in ":SIM:SCEN #...".
    std::size_t i = 0;
    while (i < m_message.size() && (m_message[i] == ' ' || m_message[i] == '\t'))
        ++i;
    if (i < m_message.size() && m_message[i] == ':')
        ++i;
    std::size_t colon = m_message.find(':', i);
    if (colon == std::string::npos)
        return false;
    std::size_t end = colon + 1;
    while (end < m_message.size() && std::isalnum(static_cast<unsigned char>(m_message[end])))
        ++end;
    if (end == m_message.size())
        return false; // header still incomplete
    std::string_view first(m_message.data() + i, colon - i);
    std::string_view second(m_message.data() + colon + 1, end - colon - 1);
    return matchesMnemonic(first, "SIMulation") && matchesMnemonic(second, "SCENe");
}

void MessageFramer::beginDiscard()
{
    m_discarding = true;
    m_message.clear();
    m_message.shrink_to_fit();
    // A block's length cannot be trusted once the message is known to be bad: the discard ends
    // at the next LF, so a garbage '#9...' cannot swallow the commands that follow.
    m_followBlocks = false;
}

void MessageFramer::step(char c)
{
    switch (m_state) {
    case State::Normal:
        if (c == '"' || c == '\'') {
            m_state = State::Quote;
            m_quote = c;
        } else if (c == '#') {
            m_state = State::BlockDigits;
        }
        break;
    case State::Quote:
        if (c == m_quote)
            m_state = State::Normal; // a doubled quote re-enters Quote on the next character
        break;
    case State::BlockDigits:
        if (c >= '1' && c <= '9') {
            m_digitsLeft = c - '0';
            m_blockLength = 0;
            m_state = State::BlockLength;
        } else {
            m_state = State::Normal; // not a definite-length block (#H1F, #0, ...): the parser judges
            step(c);
        }
        break;
    case State::BlockLength:
        if (c >= '0' && c <= '9') {
            if (m_blockLength < (std::size_t(1) << 40))
                m_blockLength = m_blockLength * 10 + static_cast<std::size_t>(c - '0');
            if (--m_digitsLeft == 0) {
                m_blockLeft = m_blockLength;
                m_state = m_blockLeft > 0 ? State::BlockData : State::Normal;
            }
        } else {
            m_state = State::Normal;
            step(c);
        }
        break;
    case State::BlockData:
        if (--m_blockLeft == 0)
            m_state = State::Normal;
        break;
    }
}

bool MessageFramer::next(std::string_view data, std::size_t &used, FramedMessage &out)
{
    used = 0;
    while (used < data.size()) {
        char c = data[used++];
        bool inBlock = m_state == State::BlockData && (!m_discarding || m_followBlocks);
        if (c == '\n' && !inBlock) {
            out.overrun = m_discarding;
            out.text.clear();
            if (!m_discarding) {
                if (!m_message.empty() && m_message.back() == '\r')
                    m_message.pop_back();
                out.text.swap(m_message);
            }
            m_message.clear();
            m_state = State::Normal;
            m_size = 0;
            m_discarding = false;
            m_followBlocks = true;
            return true;
        }
        ++m_size;
        if (!m_discarding || m_followBlocks)
            step(c);
        if (m_discarding)
            continue;
        m_message.push_back(c);
        if (m_message.size() > m_maxMessage && m_message.size() > limit())
            beginDiscard();
        else if (m_state == State::BlockData && m_message.size() + m_blockLeft > limit())
            beginDiscard(); // the block declares more than the limit: no need to hold it first
    }
    return false;
}

} // namespace radar::protocol
