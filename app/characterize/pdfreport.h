#pragma once
// radar-characterize --pdf: the report as a PDF (title, date, server, configuration, the
// procedure's figures and tables), from the report JSON. Only in builds with Qt Gui.

#include <nlohmann/json.hpp>

#include <string>

namespace radar::characterize {

bool writePdfReport(const nlohmann::json &report, const std::string &path, std::string &error);

} // namespace radar::characterize
