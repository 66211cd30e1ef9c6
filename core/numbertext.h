#pragma once
// Numbers as text, always in the C locale ('.' as the decimal point, no grouping), whatever
// setlocale() or std::locale::global() say. The workbench runs the server inside QApplication,
// which sets the C library's locale from the environment: under cs_CZ, printf("%g", 3.5) writes
// "3,5" and strtod("12.5") reads 12. Everything machine-read (protocol answers, JSON, commands
// sent, YAML/CSV/PGM headers, command-line options) goes through these functions instead.

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace radar {

std::string numberText(double v, int significant = 6); // printf's %.<significant>g
std::string fixedText(double v, int decimals);          // printf's %.<decimals>f
std::string scientificText(double v, int decimals);     // printf's %.<decimals>e
std::string shortestText(double v);                     // the shortest text that reads back as v

// The whole of `text` is one finite decimal number ("12.5", "-3", "1e-4", a leading '+' too).
// No blanks, no locale: "12,5" is refused. `out` is set only on success.
bool parseNumber(std::string_view text, double &out);

// The whole of `text` is one decimal integer that fits T ("-5" is refused for unsigned T).
template <typename T>
    requires std::is_integral_v<T>
bool parseInteger(std::string_view text, T &out)
{
    if (!text.empty() && text.front() == '+') {
        text.remove_prefix(1);
        if (!text.empty() && (text.front() == '+' || text.front() == '-'))
            return false;
    }
    if (text.empty() || (std::is_unsigned_v<T> && text.front() == '-'))
        return false;
    T value{};
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size())
        return false;
    out = value;
    return true;
}

// printf-style formatting with the numbers in the C locale: a drop-in for snprintf where a
// message or an answer is built. Supports the flags - + space 0, width and precision (also *),
// the length modifiers (ignored: the argument's own type counts) and d i u x X o c s f F e E g G %.
class FormatArg {
public:
    enum class Kind { Signed, Unsigned, Double, Text };
    template <typename T>
        requires(std::is_integral_v<T> && std::is_signed_v<T>)
    FormatArg(T v) : m_kind(Kind::Signed), m_signed(v) {}
    template <typename T>
        requires(std::is_integral_v<T> && std::is_unsigned_v<T>)
    FormatArg(T v) : m_kind(Kind::Unsigned), m_unsigned(v) {}
    FormatArg(double v) : m_kind(Kind::Double), m_double(v) {}
    FormatArg(float v) : m_kind(Kind::Double), m_double(v) {}
    FormatArg(const char *v) : m_kind(Kind::Text), m_text(v ? v : "(null)") {}
    FormatArg(const std::string &v) : m_kind(Kind::Text), m_text(v) {}
    FormatArg(std::string_view v) : m_kind(Kind::Text), m_text(v) {}

    Kind kind() const { return m_kind; }
    long long asSigned() const;
    unsigned long long asUnsigned() const;
    double asDouble() const;
    std::string_view text() const { return m_text; }

private:
    Kind m_kind;
    long long m_signed = 0;
    unsigned long long m_unsigned = 0;
    double m_double = 0;
    std::string_view m_text;
};

std::string formatArgs(std::string_view format, const std::vector<FormatArg> &args);

template <typename... Args>
std::string formatText(std::string_view format, const Args &...args)
{
    return formatArgs(format, std::vector<FormatArg>{FormatArg(args)...});
}

} // namespace radar
