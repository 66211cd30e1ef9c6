#include "messageframer.h"

#include "scpitoken.h"

#include <algorithm>
#include <cstdint>

namespace radar::protocol {

MessageFramer::MessageFramer(std::size_t maxMessage, std::size_t maxSceneMessage)
    : m_maxMessage(maxMessage), m_maxScene(maxSceneMessage)
{
}

namespace {

// Length digits past this are ignored (far beyond any message limit). Capped so that
// length * 10 + 9 still fits a 32-bit std::size_t (the module's ARM), where 1 << 40 does not.
constexpr std::size_t kBlockLengthCap =
    static_cast<std::size_t>(std::min<std::uint64_t>(std::uint64_t(1) << 40, SIZE_MAX / 10 - 1));

// ASCII only: the server may run under any locale (the workbench embeds it).
bool isAsciiAlnum(char c)
{
    return (c >= '0' && c <= '9') || (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
}

} // namespace

void MessageFramer::decideHeader(bool scene)
{
    m_header = Header::Decided;
    m_scene = scene;
    m_first.clear();
    m_second.clear();
}

// Sees each byte of the message once until the first header (e.g. ":SIM:SCEN" in
// ":SIM:SCEN #...") is complete, then decides the message's limit for good. Deciding it anew
// for every byte made blanks or block data before the decision cost O(n^2).
void MessageFramer::scanHeader(char c)
{
    switch (m_header) {
    case Header::Leading:
        if (c == ' ' || c == '\t')
            return;
        m_header = Header::First;
        if (c == ':')
            return; // the root colon
        [[fallthrough]];
    case Header::First:
        if (c == ':')
            m_header = Header::Second;
        else if (m_first.size() >= kMaxMnemonic)
            decideHeader(false); // longer than any mnemonic
        else
            m_first.push_back(c);
        return;
    case Header::Second:
        if (!isAsciiAlnum(c))
            decideHeader(matchesMnemonic(m_first, "SIMulation") && matchesMnemonic(m_second, "SCENe"));
        else if (m_second.size() >= kMaxMnemonic)
            decideHeader(false);
        else
            m_second.push_back(c);
        return;
    case Header::Decided:
        return;
    }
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
            if (m_blockLength < kBlockLengthCap)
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

void MessageFramer::reset()
{
    m_message.clear();
    m_state = State::Normal;
    m_size = 0;
    m_discarding = false;
    m_followBlocks = true;
    m_header = Header::Leading;
    m_first.clear();
    m_second.clear();
    m_scene = false;
}

// Block data needs no byte-by-byte look: its length was checked against the limit when the
// block began, so it is copied in one piece.
void MessageFramer::appendBlockData(std::string_view data, std::size_t &used)
{
    std::size_t n = std::min(m_blockLeft, data.size() - used);
    m_message.append(data.data() + used, n);
    used += n;
    m_size += n;
    m_blockLeft -= n;
    if (m_blockLeft == 0)
        m_state = State::Normal;
}

bool MessageFramer::next(std::string_view data, std::size_t &used, FramedMessage &out)
{
    used = 0;
    while (used < data.size()) {
        if (m_state == State::BlockData && !m_discarding && m_header == Header::Decided) {
            appendBlockData(data, used);
            continue;
        }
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
            reset();
            return true;
        }
        ++m_size;
        if (!m_discarding || m_followBlocks)
            step(c);
        if (m_discarding)
            continue;
        scanHeader(c);
        m_message.push_back(c);
        if (m_message.size() > m_maxMessage && m_message.size() > limit())
            beginDiscard();
        else if (m_state == State::BlockData && m_message.size() + m_blockLeft > limit())
            beginDiscard(); // the block declares more than the limit: no need to hold it first
        else if (m_state == State::BlockData && m_message.capacity() < m_message.size() + m_blockLeft)
            m_message.reserve(m_message.size() + m_blockLeft + 1); // growing by doubling copies megabytes at once
    }
    return false;
}

} // namespace radar::protocol
