#include "rangecalibration.h"

#include "jsonparse.h"
#include "numbertext.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace radar {
namespace {

constexpr const char *kFormat = "radar-range-calibration";
constexpr int kVersion = 1;
const std::vector<std::string> kKeys = {"format", "version", "scale", "scale_std", "offset_m", "offset_std_m",
                                        "points", "date", "server", "config"};

std::string allowedKeys()
{
    std::string s;
    for (const auto &k : kKeys)
        s += (s.empty() ? "" : ", ") + k;
    return s;
}

// The key's number, checked against [lo, hi]; false with the sentence naming it otherwise.
bool number(const nlohmann::json &json, const char *key, double lo, double hi, double &out, std::string &error)
{
    const auto &v = json.at(key);
    if (!v.is_number()) {
        error = std::string("range calibration: \"") + key + "\" must be a number, not " + describeJson(v);
        return false;
    }
    const double x = v.get<double>();
    if (!std::isfinite(x) || x < lo || x > hi) {
        error = std::string("range calibration: \"") + key + "\" is " + describeJson(v) + "; allowed is " +
                numberText(lo) + " to " + numberText(hi);
        return false;
    }
    out = x;
    return true;
}

bool text(const nlohmann::json &json, const char *key, std::string &out, std::string &error)
{
    const auto &v = json.at(key);
    if (!v.is_string()) {
        error = std::string("range calibration: \"") + key + "\" must be a string, not " + describeJson(v);
        return false;
    }
    out = v.get<std::string>();
    return true;
}

bool header(const nlohmann::json &json, std::string &error)
{
    if (!json.is_object()) {
        error = "range calibration: must be a JSON object with the keys " + allowedKeys() + ", not " + describeJson(json);
        return false;
    }
    for (const auto &[key, value] : json.items()) {
        if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end()) {
            error = "range calibration: unknown key \"" + shortText(key) + "\"; allowed are " + allowedKeys();
            return false;
        }
    }
    for (const auto &key : kKeys) {
        if (!json.contains(key)) {
            error = "range calibration: the key \"" + key + "\" is missing (required: " + allowedKeys() + ")";
            return false;
        }
    }
    if (json["format"] != kFormat) {
        error = std::string("range calibration: \"format\" is ") + describeJson(json["format"]) + "; allowed is \"" +
                kFormat + "\"";
        return false;
    }
    if (!json["version"].is_number_integer() || json["version"].get<std::int64_t>() != kVersion) {
        error = "range calibration: \"version\" is " + describeJson(json["version"]) + "; allowed is " +
                std::to_string(kVersion);
        return false;
    }
    return true;
}

} // namespace

double RangeCalibration::applyStdM(double measuredM) const
{
    // d true / d offset = -1/scale, d true / d scale = -(m - offset)/scale^2.
    const double a = offsetStdM / scale;
    const double b = (measuredM - offsetM) / (scale * scale) * scaleStd;
    return std::sqrt(a * a + b * b);
}

std::string RangeCalibration::summary() const
{
    std::ostringstream s;
    s << "scale " << fixedText(scale, 5) << " ± " << fixedText(scaleStd, 5) << ", offset " << fixedText(offsetM, 4)
      << " ± " << fixedText(offsetStdM, 4) << " m";
    return s.str();
}

nlohmann::json toJson(const RangeCalibration &c)
{
    return {{"format", kFormat}, {"version", kVersion}, {"scale", c.scale}, {"scale_std", c.scaleStd},
            {"offset_m", c.offsetM}, {"offset_std_m", c.offsetStdM}, {"points", c.points}, {"date", c.date},
            {"server", c.server}, {"config", c.config}};
}

std::string rangeCalibrationText(const RangeCalibration &c)
{
    return toJson(c).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

bool rangeCalibrationFromJson(const nlohmann::json &json, RangeCalibration &out, std::string &error)
{
    if (!header(json, error))
        return false;
    RangeCalibration c;
    double points = 0;
    if (!number(json, "scale", kRangeCalibrationMinScale, kRangeCalibrationMaxScale, c.scale, error)
        || !number(json, "scale_std", 0, 1, c.scaleStd, error)
        || !number(json, "offset_m", -kRangeCalibrationMaxOffsetM, kRangeCalibrationMaxOffsetM, c.offsetM, error)
        || !number(json, "offset_std_m", 0, kRangeCalibrationMaxOffsetM, c.offsetStdM, error)
        || !number(json, "points", 0, 1e9, points, error) || !text(json, "date", c.date, error)
        || !text(json, "server", c.server, error))
        return false;
    if (!json["points"].is_number_integer()) {
        error = "range calibration: \"points\" must be a whole number, not " + describeJson(json["points"]);
        return false;
    }
    c.points = static_cast<int>(points);
    if (!json["config"].is_object()) {
        error = "range calibration: \"config\" must be the configuration's JSON object, not " + describeJson(json["config"]);
        return false;
    }
    c.config = json["config"];
    out = std::move(c);
    return true;
}

bool rangeCalibrationFromText(std::string_view textIn, RangeCalibration &out, std::string &error)
{
    nlohmann::json json;
    if (!parseJson(textIn, json, error, {.root = "range calibration"})) {
        error = "range calibration: " + error;
        return false;
    }
    return rangeCalibrationFromJson(json, out, error);
}

bool loadRangeCalibration(const std::string &path, RangeCalibration &out, std::string &error)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        error = path + ": cannot open the range calibration";
        return false;
    }
    std::ostringstream s;
    s << in.rdbuf();
    if (!rangeCalibrationFromText(s.str(), out, error)) {
        error = path + ": " + error;
        return false;
    }
    return true;
}

bool saveRangeCalibration(const std::string &path, const RangeCalibration &c, std::string &error)
{
    // What is written must read back: a fit outside the limits is refused here, not at load.
    RangeCalibration check;
    if (!rangeCalibrationFromJson(toJson(c), check, error))
        return false;
    const std::string temp = path + ".part";
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        out << rangeCalibrationText(c);
        if (!out.flush()) {
            error = path + ": cannot write the range calibration";
            std::error_code ec;
            std::filesystem::remove(temp, ec);
            return false;
        }
    }
    std::error_code ec;
    std::filesystem::rename(temp, path, ec);
    if (ec) {
        error = path + ": cannot write the range calibration (" + ec.message() + ")";
        std::filesystem::remove(temp, ec);
        return false;
    }
    return true;
}

bool rangeCalibrationFromReport(const nlohmann::json &report, const std::string &date, RangeCalibration &out,
                                std::string &error)
{
    if (!report.is_object() || report.value("procedure", std::string()) != "range") {
        error = "a range calibration comes from a range-accuracy report (\"procedure\": \"range\"), not from " +
                (report.is_object() && report.contains("procedure") ? describeJson(report["procedure"]) : std::string("this one"));
        return false;
    }
    const auto fit = report.find("fit");
    if (fit == report.end() || !fit->is_object()) {
        error = "the run has no calibration fit: it needs at least 3 estimates beyond the band edge at two or more "
                "true distances";
        return false;
    }
    nlohmann::json file = {{"format", kFormat}, {"version", kVersion}, {"date", date},
                           {"server", report.value("server", std::string())},
                           {"config", report.contains("config") && report["config"].is_object() ? report["config"]
                                                                                              : nlohmann::json::object()}};
    for (const char *key : {"scale", "scale_std", "offset_m", "offset_std_m"})
        file[key] = fit->contains(key) ? (*fit)[key] : nlohmann::json();
    file["points"] = fit->contains("n") ? (*fit)["n"] : nlohmann::json();
    if (!rangeCalibrationFromJson(file, out, error)) {
        error = "the run's fit is not a usable calibration: " + error;
        return false;
    }
    return true;
}

std::string utcTimestampNow()
{
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    char buffer[32];
    std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &utc);
    return buffer;
}

void calibrateProfile(const std::vector<float> &db, double binM, const RangeCalibration &c, std::vector<float> &out,
                      double &outBinM)
{
    outBinM = binM / c.scale;
    out.resize(db.size());
    // True range j * outBinM is measured at scale * j * outBinM + offset = j * binM + offset,
    // i.e. a constant shift of offset / binM bins.
    const double shift = binM > 0 ? c.offsetM / binM : 0.0;
    const auto n = static_cast<double>(db.size());
    for (std::size_t j = 0; j < out.size(); ++j) {
        const double x = static_cast<double>(j) + shift;
        if (!(x >= 0) || x > n - 1) {
            out[j] = -200.0f;
            continue;
        }
        const auto k = static_cast<std::size_t>(x);
        const double f = x - static_cast<double>(k);
        if (k + 1 >= db.size() || f == 0) {
            out[j] = db[k];
            continue;
        }
        const double p = (1 - f) * std::pow(10.0, db[k] / 10.0) + f * std::pow(10.0, db[k + 1] / 10.0);
        out[j] = p > 0 ? static_cast<float>(10.0 * std::log10(p)) : -200.0f;
    }
}

std::vector<std::string> rangeCalibrationMismatch(const RangeCalibration &calibration, const nlohmann::json &current)
{
    // What only decides which peaks are reported, not where they are.
    static const char *const kNotRange[] = {"config_id",   "step",           "detector_mode", "threshold_db", "cfar_kind",
                                            "guard_cells", "training_cells", "pfa",           "os_rank",      "band_only"};
    std::vector<std::string> keys;
    if (!calibration.config.is_object() || !current.is_object())
        return keys;
    for (const auto &[key, value] : calibration.config.items()) {
        if (std::find(std::begin(kNotRange), std::end(kNotRange), key) != std::end(kNotRange))
            continue;
        const auto it = current.find(key);
        if (it != current.end() && *it != value)
            keys.push_back(key);
    }
    return keys;
}

} // namespace radar
