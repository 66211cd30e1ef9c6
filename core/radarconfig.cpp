#include "radarconfig.h"

#include "scpitoken.h"

#include <array>
#include <utility>

namespace radar {
namespace {

template <typename E, std::size_t N>
std::optional<E> parseEnum(std::string_view s, const std::array<std::pair<E, const char *>, N> &mnemonics)
{
    for (const auto &[value, mnemonic] : mnemonics) {
        if (matchesMnemonic(s, mnemonic))
            return value;
    }
    return std::nullopt;
}

// SCPI mnemonics: capitals are the short form.
constexpr std::array<std::pair<SweepPattern, const char *>, 2> kPatterns{{
    {SweepPattern::Saw, "SAW"}, {SweepPattern::Triangle, "TRIangle"}}};
constexpr std::array<std::pair<WindowKind, const char *>, 4> kWindows{{
    {WindowKind::Rectangular, "RECTangular"}, {WindowKind::Hann, "HANN"},
    {WindowKind::Hamming, "HAMMing"}, {WindowKind::Blackman, "BLACkman"}}};
constexpr std::array<std::pair<DetectorMode, const char *>, 3> kModes{{
    {DetectorMode::Max, "MAX"}, {DetectorMode::Threshold, "THReshold"}, {DetectorMode::Cfar, "CFAR"}}};
constexpr std::array<std::pair<CfarKind, const char *>, 2> kCfarKinds{{
    {CfarKind::CellAveraging, "CA"}, {CfarKind::OrderedStatistic, "OS"}}};
constexpr std::array<std::pair<RampProcessing, const char *>, 2> kRampModes{{
    {RampProcessing::WholeCapture, "WHOLe"}, {RampProcessing::PerRamp, "RAMP"}}};

} // namespace

RadarConfig thesisWholeCaptureConfig()
{
    RadarConfig c;
    c.processing.ramps = RampProcessing::WholeCapture;
    return c;
}

std::string_view toString(SweepPattern v) { return v == SweepPattern::Saw ? "SAW" : "TRIANGLE"; }

std::string_view toString(WindowKind v)
{
    switch (v) {
    case WindowKind::Rectangular: return "RECTANGULAR";
    case WindowKind::Hann: return "HANN";
    case WindowKind::Hamming: return "HAMMING";
    case WindowKind::Blackman: return "BLACKMAN";
    }
    return "RECTANGULAR";
}

std::string_view toString(DetectorMode v)
{
    switch (v) {
    case DetectorMode::Max: return "MAX";
    case DetectorMode::Threshold: return "THRESHOLD";
    case DetectorMode::Cfar: return "CFAR";
    }
    return "CFAR";
}

std::string_view toString(CfarKind v) { return v == CfarKind::CellAveraging ? "CA" : "OS"; }
std::string_view toString(RampProcessing v) { return v == RampProcessing::WholeCapture ? "WHOLE" : "RAMP"; }

std::optional<SweepPattern> parseSweepPattern(std::string_view s) { return parseEnum(s, kPatterns); }
std::optional<WindowKind> parseWindowKind(std::string_view s) { return parseEnum(s, kWindows); }
std::optional<DetectorMode> parseDetectorMode(std::string_view s) { return parseEnum(s, kModes); }
std::optional<CfarKind> parseCfarKind(std::string_view s) { return parseEnum(s, kCfarKinds); }
std::optional<RampProcessing> parseRampProcessing(std::string_view s) { return parseEnum(s, kRampModes); }

} // namespace radar
