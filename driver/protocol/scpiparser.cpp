#include "scpiparser.h"


namespace radar::protocol {

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r'; }
// ASCII only, not std::isalpha: the C library's locale would let other bytes into mnemonics.
bool isMnemonicStart(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }
bool isMnemonicChar(char c) { return isMnemonicStart(c) || (c >= '0' && c <= '9') || c == '_'; }
bool isPrintable(char c)
{
    auto u = static_cast<unsigned char>(c);
    return u >= 0x20 && u < 0x7f;
}

// Length of a definite-length block starting at s[i] == '#', or 0 when malformed.
std::size_t blockExtent(std::string_view s, std::size_t i, std::size_t &dataStart, std::size_t &dataLength)
{
    if (i + 1 >= s.size() || s[i + 1] < '1' || s[i + 1] > '9')
        return 0;
    std::size_t digits = static_cast<std::size_t>(s[i + 1] - '0');
    if (i + 2 + digits > s.size())
        return 0;
    std::size_t len = 0;
    for (std::size_t k = 0; k < digits; ++k) {
        char c = s[i + 2 + k];
        if (c < '0' || c > '9')
            return 0;
        len = len * 10 + static_cast<std::size_t>(c - '0');
        if (len > s.size())
            return 0; // longer than the whole message: cannot be complete
    }
    dataStart = i + 2 + digits;
    if (dataStart + len > s.size())
        return 0;
    dataLength = len;
    return 2 + digits + len;
}

ScpiError syntax(int c, std::string detail) { return ScpiError{c, std::move(detail)}; }

class UnitParser {
public:
    explicit UnitParser(std::string_view s) : m_s(s) {}

    ProgramUnit run()
    {
        skipSpace();
        if (m_i >= m_s.size()) {
            m_unit.error = syntax(code::SyntaxError, "empty command; expected a header such as *IDN? or CONF:ALL?");
            return std::move(m_unit);
        }
        if (parseHeader())
            parseParameters();
        return std::move(m_unit);
    }

private:
    void skipSpace()
    {
        while (m_i < m_s.size() && isSpace(m_s[m_i]))
            ++m_i;
    }

    bool fail(int c, std::string detail)
    {
        m_unit.error = syntax(c, std::move(detail));
        return false;
    }

    bool badCharacter(char c, const char *where)
    {
        if (isPrintable(c))
            return fail(code::SyntaxError, std::string("unexpected '") + c + "' " + where);
        static constexpr char kHex[] = "0123456789ABCDEF";
        auto u = static_cast<unsigned char>(c);
        return fail(code::InvalidCharacter, std::string("byte 0x") + kHex[u >> 4] + kHex[u & 15] + " " + where +
                                                "; only printable ASCII is allowed");
    }

    bool parseMnemonic()
    {
        if (m_i >= m_s.size() || !isMnemonicStart(m_s[m_i])) {
            if (m_i >= m_s.size())
                return fail(code::SyntaxError, "header ends after ':'; expected a mnemonic");
            return badCharacter(m_s[m_i], "in header; a mnemonic starts with a letter");
        }
        std::size_t start = m_i;
        while (m_i < m_s.size() && isMnemonicChar(m_s[m_i]))
            ++m_i;
        if (m_i - start > 32)
            return fail(code::SyntaxError, "mnemonic longer than 32 characters");
        m_unit.nodes.emplace_back(m_s.substr(start, m_i - start));
        return true;
    }

    bool parseHeader()
    {
        std::size_t start = m_i;
        if (m_s[m_i] == '*') {
            m_unit.common = true;
            ++m_i;
            if (!parseMnemonic())
                return false;
        } else {
            if (m_s[m_i] == ':') {
                m_unit.rooted = true;
                ++m_i;
            }
            if (!parseMnemonic())
                return false;
            while (m_i < m_s.size() && m_s[m_i] == ':') {
                ++m_i;
                if (!parseMnemonic())
                    return false;
            }
        }
        if (m_i < m_s.size() && m_s[m_i] == '?') {
            m_unit.query = true;
            ++m_i;
        }
        m_unit.header = std::string(m_s.substr(start, m_i - start));
        if (m_i < m_s.size() && !isSpace(m_s[m_i]))
            return badCharacter(m_s[m_i], "after the header; a space separates header and parameters");
        return true;
    }

    void parseParameters()
    {
        skipSpace();
        if (m_i >= m_s.size())
            return;
        while (true) {
            skipSpace();
            if (!parseParameter())
                return;
            skipSpace();
            if (m_i >= m_s.size())
                return;
            if (m_s[m_i] != ',') {
                badCharacter(m_s[m_i], "after a parameter; parameters are separated by ','");
                return;
            }
            ++m_i;
        }
    }

    bool parseParameter()
    {
        if (m_i >= m_s.size() || m_s[m_i] == ',')
            return fail(code::SyntaxError, "empty parameter in " + excerpt(m_unit.header));
        char c = m_s[m_i];
        if (c == '"' || c == '\'')
            return parseString(c);
        if (c == '#' && m_i + 1 < m_s.size() && m_s[m_i + 1] >= '0' && m_s[m_i + 1] <= '9')
            return parseBlock();
        std::size_t start = m_i;
        while (m_i < m_s.size() && !isSpace(m_s[m_i]) && m_s[m_i] != ',') {
            char t = m_s[m_i];
            if (!isPrintable(t))
                return badCharacter(t, "in a parameter");
            if (t == '"' || t == '\'' || t == ';' || t == '#')
                return badCharacter(t, "inside a parameter");
            ++m_i;
        }
        m_unit.params.push_back({Parameter::Type::Token, std::string(m_s.substr(start, m_i - start))});
        return true;
    }

    bool parseString(char quote)
    {
        std::string text;
        ++m_i;
        while (m_i < m_s.size()) {
            char c = m_s[m_i++];
            if (c == quote) {
                if (m_i < m_s.size() && m_s[m_i] == quote) {
                    text += quote;
                    ++m_i;
                    continue;
                }
                m_unit.params.push_back({Parameter::Type::String, std::move(text)});
                return true;
            }
            if (!isPrintable(c))
                return badCharacter(c, "in a string");
            text += c;
        }
        return fail(code::SyntaxError, "string not terminated; close it with the quote it opened with");
    }

    bool parseBlock()
    {
        std::size_t dataStart = 0, dataLength = 0;
        std::size_t extent = blockExtent(m_s, m_i, dataStart, dataLength);
        if (extent == 0) {
            if (m_s[m_i + 1] == '0')
                return fail(code::SyntaxError, "indefinite-length block #0 is not supported; use #<d><len><bytes>");
            return fail(code::SyntaxError, "malformed block; expected #<d><len> and exactly len bytes");
        }
        m_unit.params.push_back({Parameter::Type::Block, std::string(m_s.substr(dataStart, dataLength))});
        m_i += extent;
        return true;
    }

    std::string_view m_s;
    std::size_t m_i = 0;
    ProgramUnit m_unit;
};

} // namespace

std::vector<std::string_view> splitUnits(std::string_view message)
{
    std::vector<std::string_view> units;
    std::size_t start = 0;
    std::size_t i = 0;
    while (i < message.size()) {
        char c = message[i];
        if (c == '"' || c == '\'') {
            std::size_t close = message.find(c, i + 1);
            i = close == std::string_view::npos ? message.size() : close + 1;
            continue;
        }
        if (c == '#') {
            std::size_t ds = 0, dl = 0;
            std::size_t extent = blockExtent(message, i, ds, dl);
            if (extent > 0) {
                i += extent;
                continue;
            }
        }
        if (c == ';') {
            units.push_back(message.substr(start, i - start));
            start = i + 1;
        }
        ++i;
    }
    units.push_back(message.substr(start));
    return units;
}

ProgramUnit parseUnit(std::string_view unit)
{
    return UnitParser(unit).run();
}

std::vector<ProgramUnit> parseMessage(std::string_view message)
{
    std::vector<ProgramUnit> units;
    auto parts = splitUnits(message);
    // A message of white space only is an empty message, not an error (an instrument ignores it).
    if (parts.size() == 1 && parts[0].find_first_not_of(" \t\r") == std::string_view::npos)
        return units;
    // Sized once: growing a vector of thousands of units (a 64 KiB message of "X?;X?;...")
    // reallocated and faulted in fresh memory at every doubling, 15 times slower per byte.
    units.reserve(parts.size());
    for (auto part : parts)
        units.push_back(parseUnit(part));
    return units;
}

} // namespace radar::protocol
