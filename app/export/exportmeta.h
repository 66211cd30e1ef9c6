#pragma once
// JSON summaries of a recording's session and configurations, written beside array exports.

#include "recordingreader.h"

#include <nlohmann/json.hpp>

namespace radar::exporting {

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
        j["scene"] = nlohmann::json::parse(s.sceneJson, nullptr, false);
    return j;
}

// {"<config_id>": {"config": {...}, "derived": {...}}}; text that is not JSON is kept as a string.
inline nlohmann::json configsJson(const recording::RecordingReader &reader)
{
    nlohmann::json j = nlohmann::json::object();
    for (const auto &c : reader.configs()) {
        auto config = nlohmann::json::parse(c.json, nullptr, false);
        auto derived = nlohmann::json::parse(c.derivedJson, nullptr, false);
        j[std::to_string(c.configId)] = {{"config", config.is_discarded() ? nlohmann::json(c.json) : config},
                                         {"derived", derived.is_discarded() ? nlohmann::json(c.derivedJson) : derived}};
    }
    return j;
}

} // namespace radar::exporting
