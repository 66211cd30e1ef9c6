#include "derivedparams.h"

#include "numbertext.h"
#include "physics.h"

#include <algorithm>
#include <cmath>

namespace radar {
namespace {

int deriveStep(const DdsConfig &dds)
{
    // protocol.md: STEP = round(BW / (NINCR * 6103.515625 Hz)), at least 1.
    const double step = std::round(dds.bandwidthHz / (dds.nincr * kDdsFrequencyUnitHz));
    if (!std::isfinite(step))
        return 1;
    return static_cast<int>(std::clamp(step, 1.0, 1.0e9));
}

std::string rampWarning(const DerivedParams &d)
{
    // C-locale numbers: this text is part of the CONFigure:DERived? JSON answer.
    return formatText("the capture holds %.2f ramps, not a whole number: the FFT's periodicity "
                      "assumption is broken (use %d samples for %ld ramps)",
                      d.rampsPerCapture,
                      static_cast<int>(std::lround(std::max(1.0, std::round(d.rampsPerCapture)) * d.samplesPerRamp)),
                      std::max(1L, std::lround(d.rampsPerCapture)));
}

} // namespace

int DerivedParams::binOfRange(double rangeM) const
{
    if (binM <= 0 || binCount <= 0)
        return 0;
    const long bin = std::lround(rangeM / binM);
    return static_cast<int>(std::clamp<long>(bin, 0, binCount - 1));
}

DerivedParams derive(const RadarConfig &config)
{
    const DdsConfig &dds = config.dds;
    DerivedParams d;
    d.step = deriveStep(dds);
    d.startHz = kDdsFrequencyUnitHz * static_cast<double>(dds.fstart);   // eq. 4.1
    d.sweepS = dds.nincr * dds.slope * kSlopeUnitS;                       // T = NINCR * T_base
    d.bandwidthHz = dds.nincr * d.step * kDdsFrequencyUnitHz;             // BW = NINCR * DeltaF
    d.carrierHz = d.startHz + d.bandwidthHz / 2.0;
    d.wavelengthM = kSpeedOfLight / d.carrierHz;
    d.sampleRateHz = kAdcRateHz / config.adc.divider;                      // decimated rate
    d.fftLength = config.adc.samples * config.processing.padding;
    d.binCount = d.fftLength / 2 + 1;
    d.binHz = d.sampleRateHz / d.fftLength;                                // eq. 3.10
    d.rangePerHzM = kSpeedOfLight * d.sweepS / (2.0 * d.bandwidthHz);     // eq. 3.5
    d.binM = d.binHz * d.rangePerHzM;
    d.rangeResolutionM = kSpeedOfLight / (2.0 * d.bandwidthHz);       // FMCW resolution c / 2B
    d.rangeMinM = kIfLowEdgeHz * d.rangePerHzM;
    d.rangeMaxM = std::min(kIfHighEdgeHz, d.sampleRateHz / 2.0) * d.rangePerHzM;
    d.unambiguousRangeM = kSpeedOfLight * d.sweepS / 2.0;                 // eq. 3.4
    d.captureS = config.adc.samples / d.sampleRateHz;
    d.samplesPerRamp = d.sweepS * d.sampleRateHz;
    d.rampsPerCapture = d.captureS / d.sweepS;
    const double fraction = std::abs(d.rampsPerCapture - std::round(d.rampsPerCapture));
    d.wholeRamps = d.rampsPerCapture >= 0.95 && fraction <= 0.05;
    // The IF is invalid from the ramp start until the echo from the farthest measurable range
    // is back and the DDS has settled (thesis 3.4.1).
    const double invalidS = kRampFlybackS + 2.0 * d.rangeMaxM / kSpeedOfLight;
    d.transitionSamples = std::max(1, static_cast<int>(std::ceil(invalidS * d.sampleRateHz)));
    d.framePeriodS = d.captureS + kAcquisitionOverheadS;
    d.frameRateHz = 1.0 / d.framePeriodS;
    if (!d.wholeRamps)
        d.warnings.push_back(rampWarning(d));
    d.perRampFits = d.rampsPerCapture >= 0.95 && d.samplesPerRamp - d.transitionSamples >= 8;
    // Per ramp is the default, so a capture shorter than a ramp (NINCR 4095) is not refused:
    // it is processed whole, and said so.
    if (config.processing.ramps == RampProcessing::PerRamp && !d.perRampFits)
        d.warnings.push_back(formatText("per-ramp processing needs a whole ramp of at least 8 valid samples; the capture "
                                        "holds %.2f ramps of %.1f samples (%d invalid), so it is processed whole",
                                        d.rampsPerCapture, d.samplesPerRamp, d.transitionSamples));
    return d;
}

} // namespace radar
