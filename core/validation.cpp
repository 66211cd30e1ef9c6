#include "validation.h"

#include "derivedparams.h"
#include "physics.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace radar {
namespace {

std::string format(const char *fmt, auto... args)
{
    char text[256];
    std::snprintf(text, sizeof text, fmt, args...);
    return text;
}

void checkIntRange(std::vector<FieldError> &errors, const char *field, const char *label, long value, long lo, long hi)
{
    if (value < lo || value > hi)
        errors.push_back({field, -222, format("%s %ld is out of range; allowed %ld to %ld", label, value, lo, hi)});
}

void validateDds(const DdsConfig &dds, std::vector<FieldError> &errors)
{
    checkIntRange(errors, "slope", "SLOPE", dds.slope, ConfigLimits::slopeMin, ConfigLimits::slopeMax);
    checkIntRange(errors, "nincr", "NINCR", dds.nincr, ConfigLimits::nincrMin, ConfigLimits::nincrMax);
    if (!std::isfinite(dds.bandwidthHz) || dds.bandwidthHz <= 0) {
        errors.push_back({"bandwidth_hz", -222, "bandwidth must be a positive number of Hz"});
        return;
    }
    if (dds.nincr < ConfigLimits::nincrMin || dds.nincr > ConfigLimits::nincrMax)
        return; // STEP and band checks need a valid NINCR
    const double stepExact = dds.bandwidthHz / (dds.nincr * kDdsFrequencyUnitHz);
    if (std::round(stepExact) < 1) {
        errors.push_back({"bandwidth_hz", -221,
                          format("bandwidth %.6g Hz with NINCR %d gives STEP 0; the smallest bandwidth is %.6g Hz "
                                 "(NINCR x 6103.515625 Hz, STEP 1)",
                                 dds.bandwidthHz, dds.nincr, dds.nincr * kDdsFrequencyUnitHz)});
        return;
    }
    const double realBw = dds.nincr * std::round(stepExact) * kDdsFrequencyUnitHz;
    const double start = dds.fstart * kDdsFrequencyUnitHz;
    if (realBw > kBandHighHz - kBandLowHz) {
        errors.push_back({"bandwidth_hz", -222,
                          format("bandwidth %.6g Hz exceeds the 250 MHz ISM band (24.000-24.250 GHz)", realBw)});
    } else if (dds.fstart < ConfigLimits::fstartMin() || start + realBw > kBandHighHz + 1e-3) {
        errors.push_back({"fstart", dds.fstart < ConfigLimits::fstartMin() ? -222 : -221,
                          format("FSTART %lld sweeps %.6f-%.6f GHz, outside the 24.000-24.250 GHz band; allowed "
                                 "FSTART %lld to %lld for this bandwidth",
                                 static_cast<long long>(dds.fstart), start / 1e9, (start + realBw) / 1e9,
                                 static_cast<long long>(ConfigLimits::fstartMin()),
                                 static_cast<long long>(ConfigLimits::fstartMax(realBw)))});
    }
}

void validateAdc(const AdcConfig &adc, std::vector<FieldError> &errors)
{
    checkIntRange(errors, "divider", "divider", adc.divider, ConfigLimits::dividerMin, ConfigLimits::dividerMax);
    if (adc.samples < ConfigLimits::samplesMin) {
        errors.push_back({"samples", -222,
                          format("samples %d is below the minimum of %d", adc.samples, ConfigLimits::samplesMin)});
        return;
    }
    const long raw = static_cast<long>(adc.samples) * adc.divider;
    const bool dividerValid = adc.divider >= ConfigLimits::dividerMin && adc.divider <= ConfigLimits::dividerMax;
    if (dividerValid && raw > kCaptureBufferSamples) {
        errors.push_back({"samples", -222,
                          format("samples %d x divider %d = %ld exceeds the %d-sample capture buffer; allowed "
                                 "at most %d samples with divider %d",
                                 adc.samples, adc.divider, raw, kCaptureBufferSamples,
                                 kCaptureBufferSamples / adc.divider, adc.divider)});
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
        errors.push_back({"threshold_db", -222,
                          format("threshold %g dB is out of range; allowed %g to %g dB", det.thresholdDb,
                                 ConfigLimits::thresholdMinDb, ConfigLimits::thresholdMaxDb)});
    }
    checkIntRange(errors, "guard_cells", "guard cells", det.guardCells, 0, ConfigLimits::guardMax);
    checkIntRange(errors, "training_cells", "training cells", det.trainingCells, ConfigLimits::trainingMin,
                  ConfigLimits::trainingMax);
    if (!(det.falseAlarmProbability >= ConfigLimits::pfaMin && det.falseAlarmProbability <= ConfigLimits::pfaMax)) {
        errors.push_back({"pfa", -222,
                          format("false-alarm probability %g is out of range; allowed %g to %g",
                                 det.falseAlarmProbability, ConfigLimits::pfaMin, ConfigLimits::pfaMax)});
    }
    checkIntRange(errors, "os_rank", "OS-CFAR rank", det.osRank, 0, 2L * det.trainingCells);
}

void validateCombination(const RadarConfig &config, std::vector<FieldError> &errors)
{
    if (!errors.empty())
        return;
    if (config.processing.ramps == RampProcessing::PerRamp) {
        const DerivedParams d = derive(config);
        if (d.samplesPerRamp - d.transitionSamples < 8) {
            errors.push_back({"ramps", -221,
                              format("per-ramp processing needs at least 8 valid samples per ramp; this "
                                     "configuration has %.1f samples per ramp and %d invalid",
                                     d.samplesPerRamp, d.transitionSamples)});
        } else if (d.rampsPerCapture < 0.95) {
            errors.push_back({"ramps", -221,
                              format("per-ramp processing needs at least one whole ramp; the capture holds %.2f",
                                     d.rampsPerCapture)});
        }
    }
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
    validateCombination(config, errors);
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
