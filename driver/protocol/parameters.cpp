#include "parameters.h"

#include "numbertext.h"
#include "scpitoken.h"

#include <charconv>
#include <cmath>
#include <limits>

namespace radar::protocol {

namespace {

bool isDigit(char c)
{
    return c >= '0' && c <= '9'; // not std::isdigit: that one follows the C library's locale
}

bool digitsAt(std::string_view t, std::size_t &i)
{
    std::size_t start = i;
    while (i < t.size() && isDigit(t[i]))
        ++i;
    return i > start;
}

std::string choicesText(const std::vector<std::string_view> &choices)
{
    std::string s;
    for (std::size_t i = 0; i < choices.size(); ++i) {
        if (i)
            s += i + 1 == choices.size() ? " or " : ", ";
        s += choices[i];
    }
    return s;
}

ScpiError notNumber(const Parameter &p, std::string_view name)
{
    if (p.type != Parameter::Type::Token)
        return {code::DataTypeError, std::string(name) + " must be a number, not a string or block"};
    return {code::DataTypeError, std::string(name) + ": '" + excerpt(p.text) + "' is not a number (decimal such as 250e6, or MIN, MAX, DEF)"};
}

// The text of a checked decimal as a double, with core's C-locale reader: the workbench runs the
// server under QApplication's locale, where strtod read "12.5" as 12.
std::optional<double> toDouble(std::string_view t, bool negativeExponent)
{
    double v = 0;
    if (parseNumber(t, v))
        return v;
    if (negativeExponent)
        return t.front() == '-' ? -0.0 : 0.0; // a checked decimal refused for this: underflow, zero as strtod had it
    return std::nullopt;
}

template <typename T>
std::string integerText(T v)
{
    char buf[24];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

} // namespace

std::optional<double> parseDecimal(std::string_view t)
{
    std::size_t i = 0;
    if (i < t.size() && (t[i] == '+' || t[i] == '-'))
        ++i;
    bool mantissa = digitsAt(t, i);
    if (i < t.size() && t[i] == '.') {
        ++i;
        mantissa = digitsAt(t, i) || mantissa;
    }
    if (!mantissa)
        return std::nullopt;
    bool negativeExponent = false;
    if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
        ++i;
        if (i < t.size() && (t[i] == '+' || t[i] == '-'))
            negativeExponent = t[i++] == '-';
        if (!digitsAt(t, i))
            return std::nullopt;
    }
    // With at most 64 characters the mantissa alone can neither overflow nor underflow, so an
    // out-of-range result with a negative exponent is an underflow.
    if (i != t.size() || t.size() > 64)
        return std::nullopt;
    return toDouble(t, negativeExponent);
}

std::string formatNumber(double v)
{
    if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15)
        return integerText(static_cast<long long>(v));
    return numberText(v, 10); // %.10g in the C locale, whatever the process's
}

ScpiError readAnyNumber(const Parameter &p, std::string_view name, double &out)
{
    if (p.type != Parameter::Type::Token)
        return notNumber(p, name);
    auto v = parseDecimal(p.text);
    if (!v)
        return notNumber(p, name);
    out = *v;
    return {};
}

ScpiError readNumber(const Parameter &p, std::string_view name, const NumericLimits &limits, double &out)
{
    if (p.type == Parameter::Type::Token) {
        if (matchesMnemonic(p.text, "MINimum")) {
            out = limits.min;
            return {};
        }
        if (matchesMnemonic(p.text, "MAXimum")) {
            out = limits.max;
            return {};
        }
        if (matchesMnemonic(p.text, "DEFault")) {
            out = limits.def;
            return {};
        }
    }
    double v = 0;
    if (ScpiError e = readAnyNumber(p, name, v); e.failed())
        return e;
    if (v < limits.min || v > limits.max)
        return {code::DataOutOfRange, std::string(name) + " " + excerpt(p.text) + " is outside " + formatNumber(limits.min) + " to " +
                                          formatNumber(limits.max)};
    out = v;
    return {};
}

ScpiError readInteger(const Parameter &p, std::string_view name, const NumericLimits &limits, long long &out)
{
    double v = 0;
    if (ScpiError e = readNumber(p, name, limits, v); e.failed())
        return e;
    if (v != std::floor(v))
        return {code::DataOutOfRange, std::string(name) + " must be an integer, got " + excerpt(p.text)};
    // The limits may be wider than long long; converting beyond it would be undefined.
    if (v < -9.2e18 || v > 9.2e18)
        return {code::DataOutOfRange, std::string(name) + " " + excerpt(p.text) + " is outside " + formatNumber(limits.min) + " to " +
                                          formatNumber(limits.max)};
    out = static_cast<long long>(v);
    return {};
}

ScpiError readUnsigned64(const Parameter &p, std::string_view name, std::uint64_t &out)
{
    constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
    auto outside = [&] {
        return ScpiError{code::DataOutOfRange, std::string(name) + " " + excerpt(p.text) + " is outside 0 to " + integerText(kMax) +
                                                   " (a whole number)"};
    };
    std::string_view t = p.text;
    if (p.type == Parameter::Type::Token && !t.empty() && t.front() == '+')
        t.remove_prefix(1);
    if (p.type == Parameter::Type::Token && !t.empty() && t.find_first_not_of("0123456789") == std::string_view::npos) {
        // Plain digits are read exactly: a double would round a 64-bit seed.
        std::uint64_t v = 0;
        auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
        if (ec != std::errc() || end != t.data() + t.size())
            return outside();
        out = v;
        return {};
    }
    double v = 0;
    if (ScpiError e = readAnyNumber(p, name, v); e.failed())
        return e;
    // 2^64 is exactly representable; anything at or above it does not fit.
    if (v < 0 || v != std::floor(v) || v >= 18446744073709551616.0)
        return outside();
    out = static_cast<std::uint64_t>(v);
    return {};
}

ScpiError readBoolean(const Parameter &p, std::string_view name, bool &out)
{
    if (p.type == Parameter::Type::Token) {
        if (equalsIgnoreCase(p.text, "ON") || p.text == "1") {
            out = true;
            return {};
        }
        if (equalsIgnoreCase(p.text, "OFF") || p.text == "0") {
            out = false;
            return {};
        }
    }
    return {code::IllegalParameterValue, std::string(name) + ": '" + excerpt(p.text) + "' is not allowed; use ON, OFF, 1 or 0"};
}

ScpiError readChoice(const Parameter &p, std::string_view name, const std::vector<std::string_view> &choices, int &out)
{
    if (p.type == Parameter::Type::Token) {
        for (std::size_t i = 0; i < choices.size(); ++i) {
            if (matchesMnemonic(p.text, choices[i])) {
                out = static_cast<int>(i);
                return {};
            }
        }
    }
    if (p.type != Parameter::Type::Token)
        return {code::DataTypeError, std::string(name) + " takes a mnemonic (" + choicesText(choices) + "), not a string or block"};
    return {code::IllegalParameterValue, std::string(name) + ": '" + excerpt(p.text) + "' is not allowed; use " + choicesText(choices)};
}

ScpiError expectCount(const ProgramUnit &unit, std::size_t min, std::size_t max)
{
    std::size_t n = unit.params.size();
    if (n < min)
        return {code::MissingParameter, excerpt(unit.header) + " needs " + std::to_string(min) + " parameter" + (min == 1 ? "" : "s") +
                                            ", got " + std::to_string(n)};
    if (n > max) {
        if (max == 0)
            return {code::ParameterNotAllowed, excerpt(unit.header) + " takes no parameter"};
        return {code::ParameterNotAllowed, excerpt(unit.header) + " takes at most " + std::to_string(max) + " parameter" +
                                               (max == 1 ? "" : "s") + ", got " + std::to_string(n)};
    }
    return {};
}

ScpiError expectCount(const ProgramUnit &unit, std::size_t n)
{
    return expectCount(unit, n, n);
}

} // namespace radar::protocol
