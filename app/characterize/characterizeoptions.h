#pragma once
// radar-characterize's command line (cli.md): the procedure, where the radar is, where the
// report and the recording go, and the procedure's own options with their defaults. Parsing
// checks everything that can be checked without the server; a bad option is one sentence
// naming it and what is allowed (exit 2).

#include "procedureparams.h"

#include <string>

namespace radar::characterize {

struct CharacterizeOptions {
    std::string procedure;    // beam, range, materials, visibility or analyse
    std::string connect, tokenFile;
    std::string out, pdf, csv;
    std::string saveCalibration; // range (and analyse of a range run): the fit as a calibration file
    std::string recording;    // empty: next to the report (chosen when the run starts)
    std::string configPath, configText;  // --config FILE and its JSON text
    bool autoSteps = false;
    bool quiet = false;
    characterization::BeamParams beam;
    characterization::RangeParams range;
    characterization::MaterialsParams materials;
    characterization::VisibilityParams visibility;
};

struct ParseResult {
    enum class Action { Run, Help, Version, BadUsage };
    Action action = Action::Run;
    std::string message;      // BadUsage: the sentence to print
};

ParseResult parseOptions(int argc, const char *const *argv, CharacterizeOptions &options);

// The --help text.
const char *usageText();

// The default recording next to the report: REPORT.radrec beside REPORT.json, or REPORT-2.radrec
// and so on when that exists (a recording is never overwritten).
std::string defaultRecordingPath(const std::string &reportPath);

} // namespace radar::characterize
