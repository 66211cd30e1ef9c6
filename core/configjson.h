#pragma once
// JSON form of the configuration (the CONFigure:ALL? answer, presets, recordings) and of the
// derived physics (CONFigure:DERived?). Keys are flat and snake_case.

#include "derivedparams.h"
#include "radarconfig.h"
#include "validation.h"

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace radar {

nlohmann::json toJson(const RadarConfig &config);
nlohmann::json toJson(const RadarConfig &config, std::uint32_t configId); // adds "config_id"
nlohmann::json toJson(const DerivedParams &derived);

// Applies the keys present in `json` on top of `base` (keys left out keep their value) and
// validates the result. Unknown keys and wrong types are errors naming the key. On any error the
// returned errors are non-empty and `out` is left unchanged.
std::vector<FieldError> fromJson(const nlohmann::json &json, const RadarConfig &base, RadarConfig &out);

// The same from text, read by core's parseJson (jsonparse.h): text that is not JSON, a number
// beyond a double (1e400) or nesting deeper than 64 is one error with code -224 (illegal
// parameter value) and rule "json" whose message names the JSON path; `root` names the text as
// a whole in that message ("CONF:ALL", "configuration 3 of the recording").
std::vector<FieldError> fromJsonText(std::string_view text, const RadarConfig &base, RadarConfig &out,
                                     const std::string &root = "configuration");

} // namespace radar
