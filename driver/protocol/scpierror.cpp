#include "scpierror.h"

namespace radar::protocol {

std::string_view standardMessage(int code)
{
    switch (code) {
    case code::NoError: return "No error";
    case code::CommandError: return "Command error";
    case code::InvalidCharacter: return "Invalid character";
    case code::SyntaxError: return "Syntax error";
    case code::DataTypeError: return "Data type error";
    case code::ParameterNotAllowed: return "Parameter not allowed";
    case code::MissingParameter: return "Missing parameter";
    case code::UndefinedHeader: return "Undefined header";
    case code::ExecutionError: return "Execution error";
    case code::CommandProtected: return "Command protected";
    case code::SettingsConflict: return "Settings conflict";
    case code::DataOutOfRange: return "Data out of range";
    case code::IllegalParameterValue: return "Illegal parameter value";
    case code::DataStale: return "Data stale";
    case code::HardwareMissing: return "Hardware missing";
    case code::QueueOverflow: return "Queue overflow";
    case code::InputBufferOverrun: return "Input buffer overrun";
    default: return "Error";
    }
}

std::string ScpiError::message() const
{
    std::string m(standardMessage(code));
    if (!detail.empty())
        m += "; " + detail;
    return m;
}

std::string excerpt(std::string_view text, std::size_t max)
{
    if (text.size() <= max)
        return std::string(text);
    std::size_t keep = max > 3 ? max - 3 : 0;
    std::string out;
    out.reserve(keep + 3);
    out.append(text.substr(0, keep));
    out.append("...");
    return out;
}

std::string formatErrorLine(int code, std::string_view message)
{
    std::string out = std::to_string(code) + ",\"";
    for (char c : message) {
        // Control characters would break the one-line answer; quotes are doubled per IEEE 488.2.
        if (c == '"')
            out += "\"\"";
        else if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f)
            out += '?';
        else
            out += c;
    }
    out += '"';
    return out;
}

} // namespace radar::protocol
