#pragma once
// Target detection on a processed spectrum: maximum, fixed threshold, CA-CFAR and OS-CFAR,
// each target refined below one bin (subbinrefiner.h) and levelled in dBFS.

#include "cfar.h"
#include "ifprocessor.h"
#include "rangecalibration.h"
#include "subbinrefiner.h"
#include "target.h"

#include <cstdint>
#include <vector>

namespace radar {

class Detector {
public:
    // Built for the processor's configuration (window, lengths and detector settings).
    explicit Detector(const IfProcessor &processor);

    // Targets strongest first. Searches the measurable band only unless detector.bandOnly is
    // false. Returns a reference to an internal buffer, valid until the next call.
    const std::vector<Target> &detect(const Spectrum &spectrum);

    // Targets' rangeM through the calibration's inverse (their bin stays the radar's);
    // nullptr = the radar's own ranges.
    void setRangeCalibration(const RangeCalibration *calibration);

private:
    void findPeaks(const Spectrum &spectrum, int lo, int hi);
    bool isCombPeak(const std::vector<float> &power, int k, int lo, int hi) const;
    Target refine(const Spectrum &spectrum, int k) const;

    DetectorConfig m_config;
    SubBinRefiner m_refiner;
    Cfar m_cfar;
    double m_binM = 0;
    RangeCalibration m_calibration; // the default (scale 1, offset 0) is the radar's own ranges
    int m_combBins = 1; // whole capture of several ramps: spacing of its comb lines
    std::vector<int> m_peaks;
    std::vector<float> m_threshold;
    std::vector<std::uint32_t> m_mask;
    std::vector<Target> m_targets;
};

} // namespace radar
