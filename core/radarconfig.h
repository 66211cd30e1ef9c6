#pragma once
// The typed radar configuration: DDS, ADC, processing and detector settings with the defaults
// of protocol.md (the thesis' best combination, Table 4.1), processed per ramp (an extension:
// see RampProcessing). Values are raw: validation and the derived physics live in validation.h
// and derivedparams.h.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace radar {

enum class SweepPattern { Saw, Triangle };
enum class WindowKind { Rectangular, Hann, Hamming, Blackman };
enum class DetectorMode { Max, Threshold, Cfar };
enum class CfarKind { CellAveraging, OrderedStatistic };
// Whole capture is the thesis' way; per-ramp drops each ramp's invalid transition and averages
// the ramps' power spectra incoherently. Per ramp is the default: a whole capture of ramps that
// each restart the sweep is a comb that pulls a reflector to the nearest line (18 cm RMS range
// error with the thesis' configuration against 1 cm per ramp). A capture that holds no whole
// ramp of at least 8 valid samples is processed whole in per-ramp mode (derive() says so).
enum class RampProcessing { WholeCapture, PerRamp };

struct DdsConfig {
    SweepPattern pattern = SweepPattern::Saw;
    std::int64_t fstart = 3932160; // 24.000 GHz
    int slope = 128;
    int nincr = 512;
    double bandwidthHz = 250.0e6;  // STEP is derived from it
    bool operator==(const DdsConfig &) const = default;
};

struct AdcConfig {
    int divider = 8;
    int samples = 288;
    bool operator==(const AdcConfig &) const = default;
};

struct ProcessingConfig {
    WindowKind window = WindowKind::Rectangular;
    int padding = 1;
    RampProcessing ramps = RampProcessing::PerRamp;
    bool operator==(const ProcessingConfig &) const = default;
};

struct DetectorConfig {
    DetectorMode mode = DetectorMode::Cfar;
    double thresholdDb = -50.0;    // dBFS, for Threshold mode
    CfarKind cfarKind = CfarKind::CellAveraging;
    int guardCells = 2;            // each side of the cell under test
    int trainingCells = 8;         // each side
    double falseAlarmProbability = 1.0e-4;
    int osRank = 0;                // k of OS-CFAR; 0 = 3/4 of the training cells
    bool bandOnly = true;          // search only between the 1 and 32 kHz band edges
    bool operator==(const DetectorConfig &) const = default;
};

struct RadarConfig {
    DdsConfig dds;
    AdcConfig adc;
    ProcessingConfig processing;
    DetectorConfig detector;
    bool operator==(const RadarConfig &) const = default;
};

// The thesis' own processing, as a named preset: the default configuration processed as one
// whole capture (its stripes included, thesis 6.1.2).
RadarConfig thesisWholeCaptureConfig();

// Names as the protocol spells them (long form, upper case): SAW, TRIANGLE, RECTANGULAR, ...
std::string_view toString(SweepPattern v);
std::string_view toString(WindowKind v);
std::string_view toString(DetectorMode v);
std::string_view toString(CfarKind v);
std::string_view toString(RampProcessing v);

// Case-insensitive; accept the SCPI short form (the capitals of the long form) and the long form.
std::optional<SweepPattern> parseSweepPattern(std::string_view s);
std::optional<WindowKind> parseWindowKind(std::string_view s);
std::optional<DetectorMode> parseDetectorMode(std::string_view s);
std::optional<CfarKind> parseCfarKind(std::string_view s);
std::optional<RampProcessing> parseRampProcessing(std::string_view s);

} // namespace radar
