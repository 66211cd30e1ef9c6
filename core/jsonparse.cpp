#include "jsonparse.h"

#include <exception>
#include <new>
#include <vector>

namespace radar {
namespace {

using Json = nlohmann::json;

// Where the parser is: one entry per open array or object, so that an error names its path.
struct Level {
    bool array = false;
    bool hasChild = false;  // a key seen (object) or an element begun (array)
    std::size_t index = 0;  // the element being read (array)
    std::string key;        // the member being read (object), already cut for messages
};

// The first pass: events only, no value is built. It stops at the first error (or at a
// container beyond the depth limit) and remembers the sentence describing it.
class CheckingSax : public nlohmann::json_sax<Json> {
public:
    explicit CheckingSax(const JsonParseOptions &options) : m_options(options) {}

    bool null() override { return scalar(); }
    bool boolean(bool) override { return scalar(); }
    bool number_integer(number_integer_t) override { return scalar(); }
    bool number_unsigned(number_unsigned_t) override { return scalar(); }
    bool number_float(number_float_t, const string_t &) override { return scalar(); }
    bool string(string_t &) override { return scalar(); }
    bool binary(binary_t &) override { return scalar(); }
    bool start_object(std::size_t) override { return open(false); }
    bool start_array(std::size_t) override { return open(true); }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }

    bool key(string_t &key) override
    {
        m_levels.back().hasChild = true;
        m_levels.back().key = shortText(key);
        m_afterValue = false;
        return true;
    }

    bool parse_error(std::size_t position, const std::string &lastToken, const nlohmann::detail::exception &ex) override
    {
        // The value at fault has had no event yet: it is the next element, or the next member.
        if (!m_levels.empty()) {
            Level &l = m_levels.back();
            if (l.array && (!l.hasChild || m_afterValue))
                value();
            else if (!l.array && m_afterValue)
                l.hasChild = false;
        }
        if (ex.id == 406) // out_of_range: number overflow; the token may be a megabyte of digits
            m_error = path() + ": the number " + shortText(lastToken) + " at byte " + std::to_string(position) +
                      " is too large; allowed: numbers of magnitude below 1.8e308";
        else
            m_error = path() + ": not valid JSON " + syntaxMessage(ex.what(), lastToken);
        return false;
    }

    const std::string &error() const { return m_error; }

private:
    bool scalar()
    {
        value();
        m_afterValue = true;
        return true;
    }

    bool value()
    {
        if (!m_levels.empty() && m_levels.back().array) {
            Level &l = m_levels.back();
            l.index = l.hasChild ? l.index + 1 : 0;
            l.hasChild = true;
        }
        return true;
    }

    bool open(bool array)
    {
        value();
        if (m_levels.size() >= m_options.maxDepth) {
            m_error = path() + ": arrays and objects are nested deeper than " + std::to_string(m_options.maxDepth) +
                      " levels; allowed: at most " + std::to_string(m_options.maxDepth);
            return false;
        }
        m_levels.push_back({array, false, 0, {}});
        m_afterValue = false;
        return true;
    }

    bool close()
    {
        m_levels.pop_back();
        m_afterValue = true;
        return true;
    }

    std::string path() const
    {
        std::string p;
        for (const Level &l : m_levels) {
            if (!l.hasChild)
                break;
            if (l.array) {
                p += '[';
                p += std::to_string(l.index);
                p += ']';
            } else {
                if (!p.empty())
                    p += '.';
                p += l.key;
            }
        }
        return p.empty() ? m_options.root : p;
    }

    // nlohmann's text without its "[json.exception...] parse error " prefix, and with the token
    // it quotes cut short (an unterminated string would quote the rest of a 4 MB input).
    static std::string syntaxMessage(std::string what, const std::string &lastToken)
    {
        if (const auto at = what.find("parse error "); at != std::string::npos)
            what.erase(0, at + 12);
        else if (const auto bracket = what.find("] "); bracket != std::string::npos)
            what.erase(0, bracket + 2);
        const std::string quoted = "last read: '" + lastToken + "'";
        if (const auto at = what.find(quoted); at != std::string::npos && lastToken.size() > 40)
            what.replace(at, quoted.size(), "last read: '" + shortText(lastToken) + "'");
        return shortText(what, 400);
    }

    const JsonParseOptions &m_options;
    std::vector<Level> m_levels;
    std::string m_error;
    bool m_afterValue = false; // the last event ended a value (so an error is in what follows)
};

// Appends `s` as a JSON string literal (at most `maxBytes` of it), never throwing.
void appendQuoted(std::string &out, std::string_view s, std::size_t maxBytes)
{
    const std::string_view cut = s.substr(0, maxBytes);
    out += Json(std::string(cut)).dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::size_t utf8Boundary(std::string_view text, std::size_t at)
{
    while (at > 0 && at < text.size() && (static_cast<unsigned char>(text[at]) & 0xC0) == 0x80)
        --at;
    return at;
}

} // namespace

bool parseJson(std::string_view text, Json &out, std::string &error, const JsonParseOptions &options)
{
    try {
        CheckingSax checker(options);
        if (!Json::sax_parse(text.data(), text.data() + text.size(), &checker)) {
            error = checker.error().empty() ? options.root + ": not valid JSON" : checker.error();
            return false;
        }
        Json parsed = Json::parse(text.data(), text.data() + text.size(), nullptr, false);
        if (parsed.is_discarded()) { // cannot happen after the first pass; kept as a guard
            error = options.root + ": not valid JSON";
            return false;
        }
        out = std::move(parsed);
        return true;
    } catch (const std::bad_alloc &) {
        error = options.root + ": not enough memory for a JSON text of " + std::to_string(text.size()) + " bytes";
    } catch (const std::exception &e) {
        error = options.root + ": cannot be read as JSON (" + shortText(e.what(), 200) + ")";
    }
    return false;
}

std::string describeJson(const Json &value, std::size_t maxChars)
{
    struct Open {
        const Json *container;
        Json::const_iterator it;
        bool first;
    };
    std::string out;
    std::vector<Open> open;
    // Each step writes at least one character, so the stack never grows beyond maxChars.
    const auto emit = [&](const Json &v) {
        if (v.is_structured()) {
            out += v.is_object() ? '{' : '[';
            open.push_back({&v, v.cbegin(), true});
        } else if (v.is_string()) {
            appendQuoted(out, v.get_ref<const std::string &>(), maxChars + 1);
        } else if (v.is_binary()) {
            out += "<binary>";
        } else {
            out += v.dump();
        }
    };
    try {
        emit(value);
        while (!open.empty() && out.size() <= maxChars) {
            Open &top = open.back();
            if (top.it == top.container->cend()) {
                out += top.container->is_object() ? '}' : ']';
                open.pop_back();
                continue;
            }
            if (!top.first)
                out += ',';
            top.first = false;
            const auto it = top.it++;
            if (top.container->is_object()) {
                appendQuoted(out, it.key(), maxChars + 1);
                out += ':';
            }
            emit(*it);
        }
    } catch (const std::exception &) {
        out += "...";
    }
    if (out.size() > maxChars)
        out = out.substr(0, utf8Boundary(out, maxChars > 3 ? maxChars - 3 : 0)) + "...";
    return out;
}

std::string shortText(std::string_view text, std::size_t maxChars)
{
    if (text.size() <= maxChars)
        return std::string(text);
    return std::string(text.substr(0, utf8Boundary(text, maxChars > 3 ? maxChars - 3 : 0))) + "...";
}

} // namespace radar
