#pragma once
// The range calibration of one sensor (issue 12): the range-accuracy procedure fits
// measured = scale * true + offset to the refined estimates (core/characterization), the user
// saves it as a small JSON file, and the chain applies its inverse wherever target ranges are
// produced for people (Detector targets, the workbench's readouts, radar-map's profiles). Raw
// bins stay raw: a target's `bin` and every spectrum keep the radar's own axis.
//
// File (UTF-8 JSON object, every key below; no other keys):
//   {"format": "radar-range-calibration", "version": 1,
//    "scale": 1.0012, "scale_std": 0.0004, "offset_m": -0.021, "offset_std_m": 0.002,
//    "points": 380, "date": "2026-12-15T10:02:11Z", "server": "<*IDN? answer>",
//    "config": { <the configuration it was measured with, CONFigure:ALL?'s form> }}

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace radar {

struct RangeCalibration {
    double scale = 1;          // measured metres per true metre
    double offsetM = 0;        // measured range at true range 0
    double scaleStd = 0;       // standard errors of the fit
    double offsetStdM = 0;
    int points = 0;            // estimates the fit was made from
    std::string date;          // ISO 8601, UTC
    std::string server;        // *IDN? of the server it was measured on
    nlohmann::json config = nlohmann::json::object(); // the configuration it was measured with

    // The true range of a measured one: the fit's inverse.
    double apply(double measuredM) const { return (measuredM - offsetM) / scale; }
    // Its standard error at that range, from the fit's (correlation ignored: an upper bound
    // for ranges inside the measured span, where the errors' correlation is negative).
    double applyStdM(double measuredM) const;
    // "scale 1.0012 ± 0.0004, offset -0.021 ± 0.002 m" for status lines and logs.
    std::string summary() const;
};

// Sane limits: a scale outside them is a failed fit or a wrong file, not a sensor.
inline constexpr double kRangeCalibrationMinScale = 0.5;
inline constexpr double kRangeCalibrationMaxScale = 2.0;
inline constexpr double kRangeCalibrationMaxOffsetM = 2.0;

nlohmann::json toJson(const RangeCalibration &calibration);
std::string rangeCalibrationText(const RangeCalibration &calibration); // indented, ends in \n

// Strict: every key required with its type and limits, unknown keys refused. On failure false,
// `error` is one sentence naming the key and what is allowed, `out` untouched.
bool rangeCalibrationFromJson(const nlohmann::json &json, RangeCalibration &out, std::string &error);
bool rangeCalibrationFromText(std::string_view text, RangeCalibration &out, std::string &error);
// The same with the file's path in front of the error; cannot open/write named too.
bool loadRangeCalibration(const std::string &path, RangeCalibration &out, std::string &error);
// Written to a temporary file and renamed: a failed save leaves any old file as it was.
bool saveRangeCalibration(const std::string &path, const RangeCalibration &calibration, std::string &error);

// The calibration of a range-accuracy report (cli.md's JSON: "procedure" "range", its "fit",
// "server" and "config"), dated `date`. False with one sentence when the report is of another
// procedure or its fit failed (fewer than 3 estimates beyond the band edge, one distance only)
// or lies outside the limits above.
bool rangeCalibrationFromReport(const nlohmann::json &report, const std::string &date, RangeCalibration &out,
                                std::string &error);

// The keys of `current` (a configuration in CONFigure:ALL?'s form) that shape the range axis
// (sweep, ADC, processing) and differ from the configuration the calibration was measured
// with: a fit of one sweep says little about another. Detector settings do not count; empty
// when all agree or the calibration names no configuration.
std::vector<std::string> rangeCalibrationMismatch(const RangeCalibration &calibration, const nlohmann::json &current);

// Now as ISO 8601 UTC ("2026-12-15T10:02:11Z"), for "date".
std::string utcTimestampNow();

// A range profile on the calibrated axis, for consumers that place bins themselves (the
// mapping engine): out[j] is the level at true range j * outBinM, outBinM = binM / scale, read
// between the measured bins by linear interpolation of power. Bins whose measured range lies
// outside the profile are -200 dB (nothing there).
void calibrateProfile(const std::vector<float> &db, double binM, const RangeCalibration &calibration,
                      std::vector<float> &out, double &outBinM);

} // namespace radar
