#pragma once
// Typed reading of SCPI parameters: decimal numbers with MIN/MAX/DEF, integers, booleans
// (ON/OFF/1/0), mnemonics of a choice list. Every failure names the parameter and what is
// allowed.

#include "scpierror.h"
#include "scpiparser.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace radar::protocol {

struct NumericLimits {
    double min;
    double max;
    double def;
};

// Strict SCPI decimal numeric program data: [+-]digits[.digits][E[+-]digits] (no inf/nan/hex).
std::optional<double> parseDecimal(std::string_view text);

// A number in [min, max]; MIN/MINimum, MAX/MAXimum, DEF/DEFault select those values.
ScpiError readNumber(const Parameter &p, std::string_view name, const NumericLimits &limits, double &out);
// As readNumber, and the value must be an integer.
ScpiError readInteger(const Parameter &p, std::string_view name, const NumericLimits &limits, long long &out);
// A whole number 0 to 2^64-1 (seeds, sequence numbers); plain digits are read exactly.
ScpiError readUnsigned64(const Parameter &p, std::string_view name, std::uint64_t &out);
// A number without range check (limits applied by the caller's validation).
ScpiError readAnyNumber(const Parameter &p, std::string_view name, double &out);
ScpiError readBoolean(const Parameter &p, std::string_view name, bool &out);
// Index of the matching mnemonic in `choices` ("SAW", "TRIangle").
ScpiError readChoice(const Parameter &p, std::string_view name, const std::vector<std::string_view> &choices, int &out);
// Exactly `n` parameters (-109 when fewer, -108 when more).
ScpiError expectCount(const ProgramUnit &unit, std::size_t n);
ScpiError expectCount(const ProgramUnit &unit, std::size_t min, std::size_t max);

// Formats a number the way answers print them: integers without a fraction, others as %.10g
// in the C locale (whatever the process's locale is).
std::string formatNumber(double v);

} // namespace radar::protocol
