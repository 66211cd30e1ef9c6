#include "detector.h"

#include "fastmath.h"
#include "kernels.h"

#include <algorithm>
#include <cmath>

namespace radar {
namespace {

constexpr std::size_t kMaxTargets = 64;

SubBinRefiner::Input refinerInput(const IfProcessor &p)
{
    // Complex bins exist only for the whole capture; per-ramp spectra are power averages.
    return p.perRamp() ? SubBinRefiner::Input::Power : SubBinRefiner::Input::Complex;
}

// A whole capture of several ramps, each restarting the sweep's phase, is a comb: lines this
// many bins apart under the response of one ramp. 1 when there is no comb (per ramp, or a
// capture of less than about two ramps).
int combSpacingBins(const IfProcessor &p)
{
    const DerivedParams &d = p.derived();
    if (p.perRamp() || d.rampsPerCapture < 1.5 || d.samplesPerRamp <= 0)
        return 1;
    return std::max(1, static_cast<int>(std::lround(d.fftLength / d.samplesPerRamp)));
}

// CFAR cells are resolution cells: FFT bins per 1/T of the window actually used (the padding
// factor for one ramp's capture, more for the shorter per-ramp segments). In a comb a target is
// as wide as one ramp's resolution, so its cells are the ramp's: with the capture's cells the
// line beside a target between two lines fell into its training cells and the two masked each
// other (a reflector at 1.5 m went undetected). alpha is then that of the ramp cells, which is
// conservative for the noise, independent per bin.
int resolutionCellBins(const IfProcessor &p)
{
    const int comb = combSpacingBins(p);
    if (comb > 1)
        return comb;
    return std::max(1, static_cast<int>(std::lround(static_cast<double>(p.derived().fftLength) / p.windowLength())));
}

} // namespace

Detector::Detector(const IfProcessor &processor)
    : m_config(processor.config().detector),
      m_refiner(processor.config().processing.window, processor.windowLength(), processor.derived().fftLength,
                refinerInput(processor)),
      m_cfar(m_config, resolutionCellBins(processor), processor.averagedRamps()),
      m_binM(processor.derived().binM),
      m_combBins(combSpacingBins(processor))
{
    // Sized for the worst case once, so detect() does not allocate per frame.
    m_peaks.reserve(static_cast<std::size_t>(processor.derived().binCount));
    m_targets.reserve(static_cast<std::size_t>(processor.derived().binCount));
}

void Detector::findPeaks(const Spectrum &s, int lo, int hi)
{
    const std::vector<float> &p = s.power;
    m_peaks.clear();
    if (m_config.mode == DetectorMode::Max) {
        m_peaks.push_back(static_cast<int>(std::max_element(p.begin() + lo, p.begin() + hi + 1) - p.begin()));
        return;
    }
    // Candidates are marked branch-free (vectorised), then collected four bins at a time:
    // almost no bin is a peak, and a data-dependent branch per bin costs more than the test.
    // Spare zero flags let the collection read whole groups past `hi`.
    m_mask.resize(static_cast<std::size_t>(hi - lo + 1 + 4));
    std::fill(m_mask.end() - 4, m_mask.end(), 0u);
    if (m_config.mode == DetectorMode::Cfar) {
        m_cfar.thresholds(p, lo, hi, m_threshold);
        kernels::peakMask(p.data(), p.data(), m_threshold.data(), 0.0f, lo, hi, m_mask.data());
    } else {
        kernels::peakMask(p.data(), s.db.data(), nullptr, static_cast<float>(m_config.thresholdDb), lo, hi, m_mask.data());
    }
    for (std::size_t base = 0; base + 4 <= m_mask.size(); base += 4) {
        const std::uint32_t *flags = m_mask.data() + base;
        if ((flags[0] | flags[1] | flags[2] | flags[3]) == 0)
            continue;
        for (int j = 0; j < 4; ++j) {
            const int k = lo + static_cast<int>(base) + j;
            if (flags[j] && isCombPeak(p, k, lo, hi))
                m_peaks.push_back(k);
        }
    }
}

bool Detector::isCombPeak(const std::vector<float> &p, int k, int lo, int hi) const
{
    // In a comb every line is a local maximum of its neighbours; a target is the strongest line
    // within one spacing, the others are its response's sidelobes. Only lines inside the search
    // band compete: near the 1 kHz edge a target's nearest line may lie below the band (with the
    // thesis' configuration the 0.6 m line for a reflector at 0.9 m), and the stripes put it
    // on the line inside the band instead of losing it.
    for (int d = 2; d <= m_combBins; ++d) {
        if ((k - d >= lo && !(p[k] > p[k - d])) || (k + d <= hi && !(p[k] >= p[k + d])))
            return false;
    }
    return true;
}

Target Detector::refine(const Spectrum &s, int k) const
{
    const SubBinRefiner::Result r = m_refiner.input() == SubBinRefiner::Input::Complex && !s.bins.empty()
                                        ? m_refiner.refineComplex(s.bins, k)
                                        : m_refiner.refinePower(s.power, k);
    Target t;
    t.bin = k + r.offset;
    t.rangeM = m_calibration.apply(t.bin * m_binM);
    t.levelDb = s.db[k] + r.levelGainDb;
    if (m_config.mode == DetectorMode::Cfar) {
        const double noise = m_cfar.noiseAt(m_threshold, k);
        if (noise > 0)
            t.snrDb = s.db[k] - fastPowerToDb(static_cast<float>(noise));
    }
    return t;
}

void Detector::setRangeCalibration(const RangeCalibration *calibration)
{
    m_calibration = calibration ? *calibration : RangeCalibration{};
}

const std::vector<Target> &Detector::detect(const Spectrum &s)
{
    m_targets.clear();
    const int size = static_cast<int>(s.power.size());
    if (size < 3)
        return m_targets;
    // Refinement needs both neighbours, so bins 0 and size-1 are never candidates.
    const int lo = m_config.bandOnly ? std::max(1, s.firstBandBin) : 1;
    const int hi = m_config.bandOnly ? std::min(size - 2, s.lastBandBin) : size - 2;
    if (hi < lo)
        return m_targets;
    findPeaks(s, lo, hi);
    for (int k : m_peaks)
        m_targets.push_back(refine(s, k));
    std::sort(m_targets.begin(), m_targets.end(), [](const Target &a, const Target &b) { return a.levelDb > b.levelDb; });
    if (m_targets.size() > kMaxTargets)
        m_targets.resize(kMaxTargets);
    return m_targets;
}

} // namespace radar
