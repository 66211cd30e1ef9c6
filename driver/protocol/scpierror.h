#pragma once
// SCPI error codes the server uses (protocol.md) with their standard messages.

#include <string>
#include <string_view>

namespace radar::protocol {

namespace code {
inline constexpr int NoError = 0;
inline constexpr int CommandError = -100;
inline constexpr int InvalidCharacter = -101;
inline constexpr int SyntaxError = -102;
inline constexpr int DataTypeError = -104;
inline constexpr int ParameterNotAllowed = -108;
inline constexpr int MissingParameter = -109;
inline constexpr int UndefinedHeader = -113;
inline constexpr int ExecutionError = -200;
inline constexpr int CommandProtected = -203;
inline constexpr int SettingsConflict = -221;
inline constexpr int DataOutOfRange = -222;
inline constexpr int IllegalParameterValue = -224;
inline constexpr int DataStale = -230;
inline constexpr int HardwareMissing = -241;
inline constexpr int QueueOverflow = -350;
inline constexpr int InputBufferOverrun = -363;
} // namespace code

// "Data out of range" for -222, ...; "Error" for a code it does not know.
std::string_view standardMessage(int code);

struct ScpiError {
    int code = 0;
    std::string detail; // what was wrong and what is allowed; may be empty
    bool failed() const { return code != 0; }
    // The message as the queue reports it: "<standard>; <detail>".
    std::string message() const;
};

// At most `max` bytes of user input for a message ("..." marks a cut), so that an error about a
// 64 KiB header does not carry the header: messages stay short and the error queue small.
std::string excerpt(std::string_view text, std::size_t max = 64);

// `<code>,"<message>"` with embedded quotes doubled, as SYSTem:ERRor? answers.
std::string formatErrorLine(int code, std::string_view message);

} // namespace radar::protocol
