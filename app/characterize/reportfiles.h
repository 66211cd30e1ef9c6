#pragma once
// The report's files: --out (JSON), --csv (the raw per-step values), --pdf and
// --save-calibration (a range run's fit as core's RangeCalibration file). Each is written under a
// temporary name and renamed when complete, so a failure never leaves half a report.

#include "characterizeoptions.h"

#include <nlohmann/json.hpp>

#include <string>

namespace radar::characterize {

bool writeReportFiles(const CharacterizeOptions &options, const nlohmann::json &report, const std::string &csv,
                      std::string &error);
bool writeFileAtomically(const std::string &path, const std::string &text, std::string &error);
// Whether this build can write --pdf.
bool pdfSupported();

} // namespace radar::characterize
