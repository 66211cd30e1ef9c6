#pragma once
// Wall-clock helpers for the timestamps a recording stores (ns since the Unix epoch, UTC text).

#include <chrono>
#include <cstdint>
#include <ctime>
#include <string>

namespace radar::recording {

inline std::uint64_t wallClockNs()
{
    return static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
            .count());
}

// ISO 8601 with milliseconds, e.g. 2026-12-12T21:05:03.250Z.
inline std::string utcString(std::uint64_t ns)
{
    const std::time_t seconds = static_cast<std::time_t>(ns / 1000000000ULL);
    std::tm tm{};
    gmtime_r(&seconds, &tm);
    char text[64];
    const auto ms = static_cast<unsigned>((ns / 1000000ULL) % 1000ULL);
    std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03uZ", tm.tm_year + 1900, tm.tm_mon + 1,
                  tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, ms);
    return text;
}

} // namespace radar::recording
