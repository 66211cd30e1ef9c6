#pragma once
// The one way the project turns text into JSON (scenes, CONFigure:ALL, presets, mapping
// parameters, a recording's stored configuration). nlohmann::json throws on bad input (a syntax
// error, 1e400, ...), and a value nested 150,000 deep is legal to it but overflows the stack of
// anything recursive (dump(), copies, comparisons). parseJson() never throws, refuses nesting
// beyond a limit before a deep value exists, and names the JSON path at fault.

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <string_view>

namespace radar {

struct JsonParseOptions {
    std::size_t maxDepth = 64;   // nested arrays and objects; the top-level value is depth 1
    std::string root = "JSON";   // how messages name the top-level value ("scene", "CONF:ALL")
};

// Parses `text` as one JSON value. On failure returns false, `error` is one sentence naming the
// JSON path (`walls[3].height`, or options.root for the top level), what was wrong and what is
// allowed, and `out` is untouched. Never throws (out of memory included).
bool parseJson(std::string_view text, nlohmann::json &out, std::string &error, const JsonParseOptions &options = {});

// A short text of `value` for messages: dump()'s form cut to about `maxChars` characters ("..."
// marks the cut). Safe on values of any depth and size: it never recurses and stops writing at
// the limit, and never throws (invalid UTF-8 in strings is replaced).
std::string describeJson(const nlohmann::json &value, std::size_t maxChars = 40);

// `text` (a key, a name) cut to about `maxChars` characters for a message, at a UTF-8 boundary.
std::string shortText(std::string_view text, std::size_t maxChars = 40);

} // namespace radar
