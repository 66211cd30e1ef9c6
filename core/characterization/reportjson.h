#pragma once
// The report of a run as cli.md's JSON ("procedure", "server", "config", "recording" and the
// procedure's keys; more keys may be added) and as CSV of the raw per-step values (one line
// per frame). Used by the procedures for a live run and by `analyse` for a recorded one.

#include "reports.h"
#include "stepannotation.h"

#include <nlohmann/json.hpp>

#include <string>

namespace radar::characterization {

nlohmann::json reportJson(const AnyRun &run, const std::string &recordingPath);
std::string reportCsv(const AnyRun &run);

nlohmann::json toJson(const BeamReport &r);
nlohmann::json toJson(const RangeReport &r);
nlohmann::json toJson(const MaterialsReport &r);
nlohmann::json toJson(const VisibilityReport &r);

} // namespace radar::characterization
