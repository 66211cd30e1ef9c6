#include "configjson.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <functional>
#include <map>
#include <string>

namespace radar {
namespace {

using Json = nlohmann::json;
using Setter = std::function<bool(const Json &, RadarConfig &)>;

// Out-of-range integers must stay out of range (and be reported), not wrap into range.
int clampToInt(std::int64_t v)
{
    return static_cast<int>(std::clamp<std::int64_t>(v, std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
}

Setter intField(std::function<void(RadarConfig &, std::int64_t)> set)
{
    // 288.0 is accepted as 288 (JSON writers in other languages may emit it), 288.5 is not.
    return [set](const Json &v, RadarConfig &c) {
        if (v.is_number_integer()) {
            set(c, v.get<std::int64_t>());
            return true;
        }
        if (!v.is_number_float())
            return false;
        const double d = v.get<double>();
        if (!(std::abs(d) < 9.0e15) || d != std::floor(d))
            return false;
        set(c, static_cast<std::int64_t>(d));
        return true;
    };
}

Setter numberField(std::function<void(RadarConfig &, double)> set)
{
    return [set](const Json &v, RadarConfig &c) {
        if (!v.is_number())
            return false;
        set(c, v.get<double>());
        return true;
    };
}

template <typename E>
Setter enumField(std::optional<E> (*parse)(std::string_view), std::function<void(RadarConfig &, E)> set)
{
    return [parse, set](const Json &v, RadarConfig &c) {
        if (!v.is_string())
            return false;
        const auto parsed = parse(v.get<std::string>());
        if (!parsed)
            return false;
        set(c, *parsed);
        return true;
    };
}

struct FieldSpec {
    Setter set;
    const char *allowed;
};

const std::map<std::string, FieldSpec> &fieldSpecs()
{
    static const std::map<std::string, FieldSpec> specs = {
        {"pattern", {enumField<SweepPattern>(parseSweepPattern, [](RadarConfig &c, SweepPattern v) { c.dds.pattern = v; }), "\"SAW\" or \"TRIANGLE\""}},
        {"fstart", {intField([](RadarConfig &c, std::int64_t v) { c.dds.fstart = v; }), "an integer register value"}},
        {"slope", {intField([](RadarConfig &c, std::int64_t v) { c.dds.slope = clampToInt(v); }), "an integer 1-1023"}},
        {"nincr", {intField([](RadarConfig &c, std::int64_t v) { c.dds.nincr = clampToInt(v); }), "an integer 1-4095"}},
        {"bandwidth_hz", {numberField([](RadarConfig &c, double v) { c.dds.bandwidthHz = v; }), "a number of Hz"}},
        {"divider", {intField([](RadarConfig &c, std::int64_t v) { c.adc.divider = clampToInt(v); }), "an integer 1-512"}},
        {"samples", {intField([](RadarConfig &c, std::int64_t v) { c.adc.samples = clampToInt(v); }), "an integer >= 16"}},
        {"window", {enumField<WindowKind>(parseWindowKind, [](RadarConfig &c, WindowKind v) { c.processing.window = v; }), "\"RECTANGULAR\", \"HANN\", \"HAMMING\" or \"BLACKMAN\""}},
        {"padding", {intField([](RadarConfig &c, std::int64_t v) { c.processing.padding = clampToInt(v); }), "an integer 1-16"}},
        {"ramps", {enumField<RampProcessing>(parseRampProcessing, [](RadarConfig &c, RampProcessing v) { c.processing.ramps = v; }), "\"WHOLE\" or \"RAMP\""}},
        {"detector_mode", {enumField<DetectorMode>(parseDetectorMode, [](RadarConfig &c, DetectorMode v) { c.detector.mode = v; }), "\"MAX\", \"THRESHOLD\" or \"CFAR\""}},
        {"threshold_db", {numberField([](RadarConfig &c, double v) { c.detector.thresholdDb = v; }), "a number of dB"}},
        {"cfar_kind", {enumField<CfarKind>(parseCfarKind, [](RadarConfig &c, CfarKind v) { c.detector.cfarKind = v; }), "\"CA\" or \"OS\""}},
        {"guard_cells", {intField([](RadarConfig &c, std::int64_t v) { c.detector.guardCells = clampToInt(v); }), "an integer 0-32"}},
        {"training_cells", {intField([](RadarConfig &c, std::int64_t v) { c.detector.trainingCells = clampToInt(v); }), "an integer 1-64"}},
        {"pfa", {numberField([](RadarConfig &c, double v) { c.detector.falseAlarmProbability = v; }), "a probability"}},
        {"os_rank", {intField([](RadarConfig &c, std::int64_t v) { c.detector.osRank = clampToInt(v); }), "an integer"}},
        {"band_only", {[](const Json &v, RadarConfig &c) { if (!v.is_boolean()) return false; c.detector.bandOnly = v.get<bool>(); return true; }, "true or false"}},
    };
    return specs;
}

// Keys that toJson writes but that are derived or informative, accepted and ignored on input.
bool isInformativeKey(const std::string &key) { return key == "step" || key == "config_id"; }

} // namespace

Json toJson(const RadarConfig &c)
{
    const DerivedParams d = derive(c);
    return Json{
        {"pattern", toString(c.dds.pattern)},
        {"fstart", c.dds.fstart},
        {"slope", c.dds.slope},
        {"nincr", c.dds.nincr},
        {"bandwidth_hz", c.dds.bandwidthHz},
        {"step", d.step},
        {"divider", c.adc.divider},
        {"samples", c.adc.samples},
        {"window", toString(c.processing.window)},
        {"padding", c.processing.padding},
        {"ramps", toString(c.processing.ramps)},
        {"detector_mode", toString(c.detector.mode)},
        {"threshold_db", c.detector.thresholdDb},
        {"cfar_kind", toString(c.detector.cfarKind)},
        {"guard_cells", c.detector.guardCells},
        {"training_cells", c.detector.trainingCells},
        {"pfa", c.detector.falseAlarmProbability},
        {"os_rank", c.detector.osRank},
        {"band_only", c.detector.bandOnly},
    };
}

Json toJson(const RadarConfig &config, std::uint32_t configId)
{
    Json j = toJson(config);
    j["config_id"] = configId;
    return j;
}

Json toJson(const DerivedParams &d)
{
    return Json{
        {"step", d.step},
        {"start_hz", d.startHz},
        {"sweep_s", d.sweepS},
        {"bandwidth_hz", d.bandwidthHz},
        {"carrier_hz", d.carrierHz},
        {"wavelength_m", d.wavelengthM},
        {"sample_rate_hz", d.sampleRateHz},
        {"fft_length", d.fftLength},
        {"bin_count", d.binCount},
        {"bin_hz", d.binHz},
        {"range_per_hz_m", d.rangePerHzM},
        {"bin_m", d.binM},
        {"range_resolution_m", d.rangeResolutionM},
        {"range_min_m", d.rangeMinM},
        {"range_max_m", d.rangeMaxM},
        {"unambiguous_range_m", d.unambiguousRangeM},
        {"capture_s", d.captureS},
        {"samples_per_ramp", d.samplesPerRamp},
        {"ramps_per_capture", d.rampsPerCapture},
        {"whole_ramps", d.wholeRamps},
        {"transition_samples", d.transitionSamples},
        {"frame_period_s", d.framePeriodS},
        {"frame_rate_hz", d.frameRateHz},
        {"warnings", d.warnings},
    };
}

std::vector<FieldError> fromJson(const Json &json, const RadarConfig &base, RadarConfig &out)
{
    if (!json.is_object())
        return {{"", -104, "a configuration must be a JSON object", "not_object", {}}};
    RadarConfig candidate = base;
    std::vector<FieldError> errors;
    for (const auto &[key, value] : json.items()) {
        const auto it = fieldSpecs().find(key);
        if (it == fieldSpecs().end()) {
            if (!isInformativeKey(key))
                errors.push_back({key, -108, "unknown configuration key \"" + key + "\"", "unknown_key", {key}});
            continue;
        }
        if (!it->second.set(value, candidate))
            errors.push_back({key, -104, key + ": " + value.dump() + " is not valid; expected " + it->second.allowed, "type",
                              {key, value.dump(), it->second.allowed}});
    }
    if (errors.empty())
        errors = validate(candidate);
    if (errors.empty())
        out = candidate;
    return errors;
}

} // namespace radar
