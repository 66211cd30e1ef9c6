#include "configjson.h"

#include "jsonparse.h"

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

// What a setter made of a value: taken, the wrong kind of value, or an integer beyond what the
// field can hold (reported as such, never wrapped or clamped into range).
enum class Taken { Yes, WrongType, OutOfRange };
using Setter = std::function<Taken(const Json &, RadarConfig &)>;

// 288.0 is accepted as 288 (JSON writers in other languages may emit it), 288.5 is not. 2^64,
// 1e30 and unsigned values beyond int64 are out of range.
Taken readInteger(const Json &v, std::int64_t &out)
{
    if (v.is_number_unsigned()) {
        const auto u = v.get<std::uint64_t>();
        if (u > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
            return Taken::OutOfRange;
        out = static_cast<std::int64_t>(u);
        return Taken::Yes;
    }
    if (v.is_number_integer()) {
        out = v.get<std::int64_t>();
        return Taken::Yes;
    }
    if (!v.is_number_float())
        return Taken::WrongType;
    const double d = v.get<double>();
    if (!std::isfinite(d) || d != std::floor(d))
        return Taken::WrongType;
    if (!(std::abs(d) < 9.0e15)) // beyond 2^53 a double is no longer an exact integer
        return Taken::OutOfRange;
    out = static_cast<std::int64_t>(d);
    return Taken::Yes;
}

Setter int64Field(std::function<void(RadarConfig &, std::int64_t)> set)
{
    return [set](const Json &v, RadarConfig &c) {
        std::int64_t i = 0;
        const Taken taken = readInteger(v, i);
        if (taken == Taken::Yes)
            set(c, i);
        return taken;
    };
}

// A field held as int: 4294967584 must be refused, not become 288 (or INT_MAX) on the way in.
Setter intField(std::function<void(RadarConfig &, int)> set)
{
    return [set](const Json &v, RadarConfig &c) {
        std::int64_t i = 0;
        Taken taken = readInteger(v, i);
        if (taken == Taken::Yes && (i < std::numeric_limits<int>::min() || i > std::numeric_limits<int>::max()))
            taken = Taken::OutOfRange;
        if (taken == Taken::Yes)
            set(c, static_cast<int>(i));
        return taken;
    };
}

Setter numberField(std::function<void(RadarConfig &, double)> set)
{
    return [set](const Json &v, RadarConfig &c) {
        if (!v.is_number())
            return Taken::WrongType;
        set(c, v.get<double>());
        return Taken::Yes;
    };
}

Setter boolField(std::function<void(RadarConfig &, bool)> set)
{
    return [set](const Json &v, RadarConfig &c) {
        if (!v.is_boolean())
            return Taken::WrongType;
        set(c, v.get<bool>());
        return Taken::Yes;
    };
}

template <typename E>
Setter enumField(std::optional<E> (*parse)(std::string_view), std::function<void(RadarConfig &, E)> set)
{
    return [parse, set](const Json &v, RadarConfig &c) {
        if (!v.is_string())
            return Taken::WrongType;
        const auto parsed = parse(v.get_ref<const std::string &>());
        if (!parsed)
            return Taken::WrongType;
        set(c, *parsed);
        return Taken::Yes;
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
        {"fstart", {int64Field([](RadarConfig &c, std::int64_t v) { c.dds.fstart = v; }), "an integer register value"}},
        {"slope", {intField([](RadarConfig &c, int v) { c.dds.slope = v; }), "an integer 1-1023"}},
        {"nincr", {intField([](RadarConfig &c, int v) { c.dds.nincr = v; }), "an integer 1-4095"}},
        {"bandwidth_hz", {numberField([](RadarConfig &c, double v) { c.dds.bandwidthHz = v; }), "a number of Hz"}},
        {"divider", {intField([](RadarConfig &c, int v) { c.adc.divider = v; }), "an integer 1-512"}},
        {"samples", {intField([](RadarConfig &c, int v) { c.adc.samples = v; }), "an integer >= 16"}},
        {"window", {enumField<WindowKind>(parseWindowKind, [](RadarConfig &c, WindowKind v) { c.processing.window = v; }), "\"RECTANGULAR\", \"HANN\", \"HAMMING\" or \"BLACKMAN\""}},
        {"padding", {intField([](RadarConfig &c, int v) { c.processing.padding = v; }), "an integer 1-16"}},
        {"ramps", {enumField<RampProcessing>(parseRampProcessing, [](RadarConfig &c, RampProcessing v) { c.processing.ramps = v; }), "\"WHOLE\" or \"RAMP\""}},
        {"detector_mode", {enumField<DetectorMode>(parseDetectorMode, [](RadarConfig &c, DetectorMode v) { c.detector.mode = v; }), "\"MAX\", \"THRESHOLD\" or \"CFAR\""}},
        {"threshold_db", {numberField([](RadarConfig &c, double v) { c.detector.thresholdDb = v; }), "a number of dB"}},
        {"cfar_kind", {enumField<CfarKind>(parseCfarKind, [](RadarConfig &c, CfarKind v) { c.detector.cfarKind = v; }), "\"CA\" or \"OS\""}},
        {"guard_cells", {intField([](RadarConfig &c, int v) { c.detector.guardCells = v; }), "an integer 0-32"}},
        {"training_cells", {intField([](RadarConfig &c, int v) { c.detector.trainingCells = v; }), "an integer 1-64"}},
        {"pfa", {numberField([](RadarConfig &c, double v) { c.detector.falseAlarmProbability = v; }), "a probability"}},
        {"os_rank", {intField([](RadarConfig &c, int v) { c.detector.osRank = v; }), "an integer"}},
        {"band_only", {boolField([](RadarConfig &c, bool v) { c.detector.bandOnly = v; }), "true or false"}},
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
        {"per_ramp_fits", d.perRampFits},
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
            // Keys and values are cut for the message: they may be megabytes, or nested deep
            // enough that dump() would overflow the stack.
            const std::string shown = shortText(key);
            if (!isInformativeKey(key))
                errors.push_back({shown, -108, "unknown configuration key \"" + shown + "\"", "unknown_key", {shown}});
            continue;
        }
        const Taken taken = it->second.set(value, candidate);
        if (taken != Taken::Yes) {
            const std::string shown = describeJson(value);
            errors.push_back({key, taken == Taken::OutOfRange ? -222 : -104,
                              key + ": " + shown + " is not valid; expected " + it->second.allowed, "type",
                              {key, shown, it->second.allowed}});
        }
    }
    if (errors.empty())
        errors = validate(candidate);
    if (errors.empty())
        out = candidate;
    return errors;
}

std::vector<FieldError> fromJsonText(std::string_view text, const RadarConfig &base, RadarConfig &out, const std::string &root)
{
    Json json;
    std::string error;
    if (!parseJson(text, json, error, {.root = root}))
        return {{"", -224, error, "json", {error}}};
    return fromJson(json, base, out);
}

} // namespace radar
