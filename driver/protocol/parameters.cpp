#include "parameters.h"

#include "scpitoken.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace radar::protocol {

namespace {

bool digitsAt(std::string_view t, std::size_t &i)
{
    std::size_t start = i;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i])))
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
    return {code::DataTypeError, std::string(name) + ": '" + p.text + "' is not a number (decimal such as 250e6, or MIN, MAX, DEF)"};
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
    if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
        ++i;
        if (i < t.size() && (t[i] == '+' || t[i] == '-'))
            ++i;
        if (!digitsAt(t, i))
            return std::nullopt;
    }
    if (i != t.size() || t.size() > 64)
        return std::nullopt;
    std::string copy(t);
    double v = std::strtod(copy.c_str(), nullptr);
    if (!std::isfinite(v))
        return std::nullopt;
    return v;
}

std::string formatNumber(double v)
{
    char buf[48];
    if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15)
        std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(v));
    else
        std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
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
        return {code::DataOutOfRange, std::string(name) + " " + p.text + " is outside " + formatNumber(limits.min) + " to " +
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
        return {code::DataOutOfRange, std::string(name) + " must be an integer, got " + p.text};
    out = static_cast<long long>(v);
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
    return {code::IllegalParameterValue, std::string(name) + ": '" + p.text + "' is not allowed; use ON, OFF, 1 or 0"};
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
    return {code::IllegalParameterValue, std::string(name) + ": '" + p.text + "' is not allowed; use " + choicesText(choices)};
}

ScpiError expectCount(const ProgramUnit &unit, std::size_t min, std::size_t max)
{
    std::size_t n = unit.params.size();
    if (n < min)
        return {code::MissingParameter, unit.header + " needs " + std::to_string(min) + " parameter" + (min == 1 ? "" : "s") +
                                            ", got " + std::to_string(n)};
    if (n > max) {
        if (max == 0)
            return {code::ParameterNotAllowed, unit.header + " takes no parameter"};
        return {code::ParameterNotAllowed, unit.header + " takes at most " + std::to_string(max) + " parameter" +
                                               (max == 1 ? "" : "s") + ", got " + std::to_string(n)};
    }
    return {};
}

ScpiError expectCount(const ProgramUnit &unit, std::size_t n)
{
    return expectCount(unit, n, n);
}

} // namespace radar::protocol
