#include "validation.h"

#include "derivedparams.h"
#include "numbertext.h"
#include "physics.h"

#include <cmath>
#include <string>
#include <type_traits>

namespace radar {
namespace {

std::string argText(const char *v) { return v; }
// Numbers in the C locale (numbertext.h): the server may run under QApplication's locale.
std::string argText(double v) { return numberText(v, 6); }
// A value with a fixed number of decimals, for messages that need it (GHz, ramps).
std::string fixed(double v, int decimals) { return fixedText(v, decimals); }

template <typename T>
    requires std::is_integral_v<T>
std::string argText(T v)
{
    return std::to_string(v);
}

// Appends an error: the English message from `fmt`, and the rule with the same arguments as
// text, in the same order, so that a GUI can say it in another language. Doubles print as
// %.6g, the way `fmt` must print them too; other precisions are passed as strings.
void add(std::vector<FieldError> &errors, const char *field, int code, const char *rule, const char *fmt, auto... args)
{
    FieldError e;
    e.field = field;
    e.scpiCode = code;
    e.message = formatText(fmt, args...);
    e.rule = rule;
    e.args = {argText(args)...};
    errors.push_back(std::move(e));
}

void checkIntRange(std::vector<FieldError> &errors, const char *field, const char *label, long value, long lo, long hi)
{
    if (value < lo || value > hi)
        add(errors, field, -222, "range", "%s %ld is out of range; allowed %ld to %ld", label, value, lo, hi);
}

void validateDds(const DdsConfig &dds, std::vector<FieldError> &errors)
{
    checkIntRange(errors, "slope", "SLOPE", dds.slope, ConfigLimits::slopeMin, ConfigLimits::slopeMax);
    checkIntRange(errors, "nincr", "NINCR", dds.nincr, ConfigLimits::nincrMin, ConfigLimits::nincrMax);
    if (!std::isfinite(dds.bandwidthHz) || dds.bandwidthHz <= 0) {
        add(errors, "bandwidth_hz", -222, "positive", "bandwidth must be a positive number of Hz");
        return;
    }
    if (dds.nincr < ConfigLimits::nincrMin || dds.nincr > ConfigLimits::nincrMax)
        return; // STEP and band checks need a valid NINCR
    const double stepExact = dds.bandwidthHz / (dds.nincr * kDdsFrequencyUnitHz);
    if (std::round(stepExact) < 1) {
        add(errors, "bandwidth_hz", -221, "step_zero",
            "bandwidth %.6g Hz with NINCR %d gives STEP 0; the smallest bandwidth is %.6g Hz (NINCR x 6103.515625 Hz, "
            "STEP 1)",
            dds.bandwidthHz, dds.nincr, dds.nincr * kDdsFrequencyUnitHz);
        return;
    }
    const double realBw = dds.nincr * std::round(stepExact) * kDdsFrequencyUnitHz;
    const double start = dds.fstart * kDdsFrequencyUnitHz;
    if (realBw > kBandHighHz - kBandLowHz) {
        add(errors, "bandwidth_hz", -222, "band_width", "bandwidth %.6g Hz exceeds the 250 MHz ISM band (24.000-24.250 GHz)",
            realBw);
    } else if (dds.fstart < ConfigLimits::fstartMin() || start + realBw > kBandHighHz + 1e-3) {
        add(errors, "fstart", dds.fstart < ConfigLimits::fstartMin() ? -222 : -221, "band",
            "FSTART %lld sweeps %s-%s GHz, outside the 24.000-24.250 GHz band; allowed FSTART %lld to %lld for this "
            "bandwidth",
            static_cast<long long>(dds.fstart), fixed(start / 1e9, 6).c_str(), fixed((start + realBw) / 1e9, 6).c_str(),
            static_cast<long long>(ConfigLimits::fstartMin()), static_cast<long long>(ConfigLimits::fstartMax(realBw)));
    }
}

void validateAdc(const AdcConfig &adc, std::vector<FieldError> &errors)
{
    checkIntRange(errors, "divider", "divider", adc.divider, ConfigLimits::dividerMin, ConfigLimits::dividerMax);
    if (adc.samples < ConfigLimits::samplesMin) {
        add(errors, "samples", -222, "minimum", "samples %d is below the minimum of %d", adc.samples,
            ConfigLimits::samplesMin);
        return;
    }
    const long raw = static_cast<long>(adc.samples) * adc.divider;
    const bool dividerValid = adc.divider >= ConfigLimits::dividerMin && adc.divider <= ConfigLimits::dividerMax;
    if (dividerValid && raw > kCaptureBufferSamples) {
        add(errors, "samples", -222, "buffer",
            "samples %d x divider %d = %ld exceeds the %d-sample capture buffer; allowed at most %d samples with divider %d",
            adc.samples, adc.divider, raw, kCaptureBufferSamples, kCaptureBufferSamples / adc.divider, adc.divider);
    }
}

void validateProcessing(const ProcessingConfig &p, std::vector<FieldError> &errors)
{
    checkIntRange(errors, "padding", "padding", p.padding, ConfigLimits::paddingMin, ConfigLimits::paddingMax);
}

void validateDetector(const DetectorConfig &det, std::vector<FieldError> &errors)
{
    if (!std::isfinite(det.thresholdDb) || det.thresholdDb < ConfigLimits::thresholdMinDb ||
        det.thresholdDb > ConfigLimits::thresholdMaxDb) {
        const auto dB = [](double v) { return argText(v) + " dB"; };
        add(errors, "threshold_db", -222, "range", "%s %s is out of range; allowed %s to %s", "threshold",
            dB(det.thresholdDb).c_str(), dB(ConfigLimits::thresholdMinDb).c_str(), dB(ConfigLimits::thresholdMaxDb).c_str());
    }
    checkIntRange(errors, "guard_cells", "guard cells", det.guardCells, 0, ConfigLimits::guardMax);
    checkIntRange(errors, "training_cells", "training cells", det.trainingCells, ConfigLimits::trainingMin,
                  ConfigLimits::trainingMax);
    if (!(det.falseAlarmProbability >= ConfigLimits::pfaMin && det.falseAlarmProbability <= ConfigLimits::pfaMax)) {
        add(errors, "pfa", -222, "range", "%s %g is out of range; allowed %g to %g", "false-alarm probability",
            det.falseAlarmProbability, ConfigLimits::pfaMin, ConfigLimits::pfaMax);
    }
    checkIntRange(errors, "os_rank", "OS-CFAR rank", det.osRank, 0, 2L * det.trainingCells);
}

} // namespace

std::int64_t ConfigLimits::fstartMin() { return static_cast<std::int64_t>(std::ceil(kBandLowHz / kDdsFrequencyUnitHz)); }

std::int64_t ConfigLimits::fstartMax(double bandwidthHz)
{
    return static_cast<std::int64_t>(std::floor((kBandHighHz - bandwidthHz) / kDdsFrequencyUnitHz + 1e-9));
}

std::vector<FieldError> validate(const RadarConfig &config)
{
    std::vector<FieldError> errors;
    validateDds(config.dds, errors);
    validateAdc(config.adc, errors);
    validateProcessing(config.processing, errors);
    validateDetector(config.detector, errors);
    return errors;
}

std::string joinMessages(const std::vector<FieldError> &errors)
{
    std::string out;
    for (const FieldError &e : errors) {
        if (!out.empty())
            out += "; ";
        out += e.message;
    }
    return out;
}

} // namespace radar
