#include "detector.h"

#include <algorithm>
#include <cmath>

namespace radar {
namespace {

constexpr std::size_t kMaxTargets = 64;

SubBinRefiner::Input refinerInput(const IfProcessor &p)
{
    // Complex bins exist only for the whole capture; per-ramp spectra are power averages.
    return p.config().processing.ramps == RampProcessing::WholeCapture || p.derived().rampsPerCapture < 0.95
               ? SubBinRefiner::Input::Complex
               : SubBinRefiner::Input::Power;
}

// CFAR cells are resolution cells: FFT bins per 1/T of the window actually used (the padding
// factor for a whole capture, more for the shorter per-ramp segments).
int resolutionCellBins(const IfProcessor &p)
{
    return std::max(1, static_cast<int>(std::lround(static_cast<double>(p.derived().fftLength) / p.windowLength())));
}

} // namespace

Detector::Detector(const IfProcessor &processor)
    : m_config(processor.config().detector),
      m_refiner(processor.config().processing.window, processor.windowLength(), processor.derived().fftLength,
                refinerInput(processor)),
      m_cfar(m_config, resolutionCellBins(processor)),
      m_binM(processor.derived().binM)
{
    // Sized for the worst case once, so detect() does not allocate per frame.
    m_peaks.reserve(static_cast<std::size_t>(processor.derived().binCount));
    m_targets.reserve(static_cast<std::size_t>(processor.derived().binCount));
}

bool Detector::isLocalMax(const std::vector<float> &power, int i) const
{
    return power[i] > power[i - 1] && power[i] >= power[i + 1];
}

void Detector::findPeaks(const Spectrum &s, int lo, int hi)
{
    m_peaks.clear();
    const std::vector<float> &p = s.power;
    switch (m_config.mode) {
    case DetectorMode::Max: {
        const auto best = std::max_element(p.begin() + lo, p.begin() + hi + 1);
        m_peaks.push_back(static_cast<int>(best - p.begin()));
        break;
    }
    case DetectorMode::Threshold:
        for (int i = lo; i <= hi; ++i) {
            if (s.db[i] > m_config.thresholdDb && isLocalMax(p, i))
                m_peaks.push_back(i);
        }
        break;
    case DetectorMode::Cfar:
        m_cfar.thresholds(p, lo, hi, m_threshold);
        for (int i = lo; i <= hi; ++i) {
            if (p[i] > m_threshold[i] && isLocalMax(p, i))
                m_peaks.push_back(i);
        }
        break;
    }
}

Target Detector::refine(const Spectrum &s, int k) const
{
    const SubBinRefiner::Result r = m_refiner.input() == SubBinRefiner::Input::Complex && !s.bins.empty()
                                        ? m_refiner.refineComplex(s.bins, k)
                                        : m_refiner.refinePower(s.power, k);
    Target t;
    t.bin = k + r.offset;
    t.rangeM = t.bin * m_binM;
    t.levelDb = s.db[k] + r.levelGainDb;
    if (m_config.mode == DetectorMode::Cfar) {
        const double noise = m_cfar.noiseAt(m_threshold, k);
        if (noise > 0)
            t.snrDb = s.db[k] - 10.0 * std::log10(noise);
    }
    return t;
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
