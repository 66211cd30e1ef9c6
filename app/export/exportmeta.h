#pragma once
// JSON summaries of a recording's session and configurations, written beside array exports.

#include "jsonparse.h"
#include "recordingreader.h"

#include <nlohmann/json.hpp>

namespace radar::exporting {

// JSON text stored in a recording as a value, read by core's parseJson; text that is not JSON
// (or nested deeper than 64, which dump() could not print) is kept as a string. Moved, never
// copied: a copy recurses through the value.
inline nlohmann::json storedJson(const std::string &text)
{
    nlohmann::json value;
    std::string error;
    if (!parseJson(text, value, error))
        return nlohmann::json(text);
    return value;
}

inline nlohmann::json sessionJson(const recording::RecordingReader &reader)
{
    const auto &s = reader.session();
    nlohmann::json j = {{"format_version", s.formatVersion}, {"software_version", s.softwareVersion},
                        {"idn", s.idn},
                        {"source", s.source},
                        {"start_ns", s.startNs},
                        {"start_utc", s.startUtc},
                        {"frames", reader.frameCount()}};
    if (!s.sceneJson.empty())
        j["scene"] = storedJson(s.sceneJson);
    return j;
}

// {"<config_id>": {"config": {...}, "derived": {...}}}; text that is not JSON is kept as a string.
inline nlohmann::json configsJson(const recording::RecordingReader &reader)
{
    nlohmann::json j = nlohmann::json::object();
    for (const auto &c : reader.configs()) {
        nlohmann::json entry = nlohmann::json::object();
        entry["config"] = storedJson(c.json);
        entry["derived"] = storedJson(c.derivedJson);
        j[std::to_string(c.configId)] = std::move(entry);
    }
    return j;
}

} // namespace radar::exporting
