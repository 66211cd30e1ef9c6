#include "numbertext.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace radar {
namespace {

// %.*f of 1e308 has 309 digits before the point; precision is capped so that this bounds it.
constexpr int kMaxPrecision = 60;
constexpr std::size_t kBufferSize = 400;

std::string toChars(double v, std::chars_format format, int precision)
{
    char buffer[kBufferSize];
    precision = std::clamp(precision, 0, kMaxPrecision);
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v, format, precision);
    return std::string(buffer, result.ptr);
}

struct Spec {
    bool left = false, plus = false, space = false, zero = false;
    int width = 0;
    int precision = -1;
    char conversion = 0;
};

std::string integerText(unsigned long long magnitude, int base, bool upper, int precision)
{
    char buffer[72];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, magnitude, base);
    std::string digits(buffer, result.ptr);
    if (upper)
        std::transform(digits.begin(), digits.end(), digits.begin(), [](unsigned char c) { return std::toupper(c); });
    if (precision == 0 && magnitude == 0)
        return {};
    if (precision > static_cast<int>(digits.size()))
        digits.insert(0, static_cast<std::size_t>(std::min(precision, kMaxPrecision)) - digits.size(), '0');
    return digits;
}

std::string floatText(double v, const Spec &s)
{
    const int precision = s.precision < 0 ? 6 : s.precision;
    const char lower = static_cast<char>(std::tolower(static_cast<unsigned char>(s.conversion)));
    std::string text = toChars(std::fabs(v), lower == 'f' ? std::chars_format::fixed
                                            : lower == 'e' ? std::chars_format::scientific
                                                           : std::chars_format::general,
                               precision);
    if (std::isupper(static_cast<unsigned char>(s.conversion)))
        std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::toupper(c); });
    return text;
}

// Pads `body` (digits only) with its sign to the spec's width.
std::string pad(std::string body, const std::string &sign, const Spec &s, bool numeric)
{
    const std::size_t width = static_cast<std::size_t>(std::max(0, std::min(s.width, 1000)));
    const std::size_t length = body.size() + sign.size();
    if (length >= width)
        return sign + body;
    const std::size_t fill = width - length;
    if (s.left)
        return sign + body + std::string(fill, ' ');
    if (s.zero && numeric)
        return sign + std::string(fill, '0') + body;
    return std::string(fill, ' ') + sign + body;
}

std::string signOf(bool negative, const Spec &s)
{
    return negative ? "-" : s.plus ? "+" : s.space ? " " : "";
}

std::string convert(const Spec &s, const FormatArg &arg)
{
    switch (s.conversion) {
    case 'd':
    case 'i': {
        const long long v = arg.asSigned();
        const unsigned long long magnitude = v < 0 ? 0ULL - static_cast<unsigned long long>(v) : static_cast<unsigned long long>(v);
        return pad(integerText(magnitude, 10, false, s.precision), signOf(v < 0, s), s, s.precision < 0);
    }
    case 'u':
    case 'x':
    case 'X':
    case 'o': {
        const int base = s.conversion == 'u' ? 10 : s.conversion == 'o' ? 8 : 16;
        return pad(integerText(arg.asUnsigned(), base, s.conversion == 'X', s.precision), "", s, s.precision < 0);
    }
    case 'c':
        return pad(std::string(1, static_cast<char>(arg.asSigned())), "", s, false);
    case 's': {
        std::string_view text = arg.text();
        if (s.precision >= 0)
            text = text.substr(0, static_cast<std::size_t>(s.precision));
        return pad(std::string(text), "", s, false);
    }
    default: {
        const double v = arg.asDouble();
        return pad(floatText(v, s), signOf(std::signbit(v) && !std::isnan(v), s), s, std::isfinite(v));
    }
    }
}

int readNumber(std::string_view format, std::size_t &i)
{
    int n = 0;
    while (i < format.size() && std::isdigit(static_cast<unsigned char>(format[i])))
        n = std::min(n * 10 + (format[i++] - '0'), 100000);
    return n;
}

} // namespace

long long FormatArg::asSigned() const
{
    switch (m_kind) {
    case Kind::Signed: return m_signed;
    case Kind::Unsigned: return static_cast<long long>(m_unsigned);
    case Kind::Double: return static_cast<long long>(m_double);
    case Kind::Text: return 0;
    }
    return 0;
}

unsigned long long FormatArg::asUnsigned() const
{
    switch (m_kind) {
    case Kind::Signed: return static_cast<unsigned long long>(m_signed);
    case Kind::Unsigned: return m_unsigned;
    case Kind::Double: return static_cast<unsigned long long>(m_double);
    case Kind::Text: return 0;
    }
    return 0;
}

double FormatArg::asDouble() const
{
    switch (m_kind) {
    case Kind::Signed: return static_cast<double>(m_signed);
    case Kind::Unsigned: return static_cast<double>(m_unsigned);
    case Kind::Double: return m_double;
    case Kind::Text: return 0;
    }
    return 0;
}

std::string numberText(double v, int significant)
{
    return formatText("%.*g", significant, v);
}

std::string fixedText(double v, int decimals)
{
    return formatText("%.*f", decimals, v);
}

std::string scientificText(double v, int decimals)
{
    return formatText("%.*e", decimals, v);
}

std::string shortestText(double v)
{
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, result.ptr);
}

bool parseNumber(std::string_view text, double &out)
{
    if (!text.empty() && text.front() == '+') {
        text.remove_prefix(1);
        if (!text.empty() && (text.front() == '+' || text.front() == '-'))
            return false;
    }
    double value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value, std::chars_format::general);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
        return false;
    out = value;
    return true;
}

std::string formatArgs(std::string_view format, const std::vector<FormatArg> &args)
{
    std::string out;
    std::size_t next = 0;
    const auto take = [&]() -> const FormatArg * { return next < args.size() ? &args[next++] : nullptr; };
    for (std::size_t i = 0; i < format.size(); ++i) {
        if (format[i] != '%') {
            out += format[i];
            continue;
        }
        if (++i >= format.size())
            break;
        Spec s;
        for (; i < format.size(); ++i) {
            const char f = format[i];
            if (f == '-') s.left = true;
            else if (f == '+') s.plus = true;
            else if (f == ' ') s.space = true;
            else if (f == '0') s.zero = true;
            else if (f != '#') break;
        }
        if (i < format.size() && format[i] == '*') {
            ++i;
            const FormatArg *w = take();
            s.width = w ? static_cast<int>(std::clamp<long long>(w->asSigned(), -1000, 1000)) : 0;
            if (s.width < 0) {
                s.left = true;
                s.width = -s.width;
            }
        } else {
            s.width = readNumber(format, i);
        }
        if (i < format.size() && format[i] == '.') {
            ++i;
            if (i < format.size() && format[i] == '*') {
                ++i;
                const FormatArg *p = take();
                s.precision = p ? static_cast<int>(std::clamp<long long>(p->asSigned(), -1, kMaxPrecision)) : 0;
            } else {
                s.precision = std::min(readNumber(format, i), kMaxPrecision);
            }
        }
        while (i < format.size() && std::string_view("hlLqjzt").find(format[i]) != std::string_view::npos)
            ++i;
        if (i >= format.size())
            break;
        s.conversion = format[i];
        if (s.conversion == '%') {
            out += '%';
            continue;
        }
        if (std::string_view("diuxXocsfFeEgG").find(s.conversion) == std::string_view::npos)
            continue; // unknown conversion: written as nothing, like a bad printf would not crash
        if (const FormatArg *arg = take())
            out += convert(s, *arg);
    }
    return out;
}

} // namespace radar
