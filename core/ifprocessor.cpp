#include "ifprocessor.h"

#include "kernels.h"
#include "physics.h"
#include "window.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace radar {
namespace {

int rampWindowLength(const DerivedParams &d)
{
    return std::max(1, static_cast<int>(std::floor(d.samplesPerRamp)) - d.transitionSamples);
}

int rampCount(const RadarConfig &c, const DerivedParams &d)
{
    // Only ramps whose valid part lies wholly inside the capture.
    int n = 0;
    while (true) {
        const long start = std::lround(n * d.samplesPerRamp) + d.transitionSamples;
        if (start + rampWindowLength(d) > c.adc.samples)
            return n;
        ++n;
    }
}

} // namespace

IfProcessor::IfProcessor(const RadarConfig &config) : m_config(config), m_derived(derive(config))
{
    // Per ramp needs a whole ramp of enough valid samples; a capture without one is processed
    // whole (derive() warns), so that per ramp can be the default for every configuration.
    m_perRamp = config.processing.ramps == RampProcessing::PerRamp && m_derived.perRampFits;
    const bool perRamp = m_perRamp;
    m_windowLength = perRamp ? std::min(rampWindowLength(m_derived), config.adc.samples) : config.adc.samples;
    m_window = makeWindow(config.processing.window, m_windowLength);
    // A sine of amplitude A at a bin centre gives |X| = A * sum(w) / 2; normalise so that a
    // full-scale sine (A = 2048 codes) reads power 1, i.e. 0 dBFS, for every window and padding.
    const double coherent = std::accumulate(m_window.begin(), m_window.end(), 0.0);
    const double scale = 2.0 / (coherent * kAdcFullScaleCode);
    m_powerScale = static_cast<float>(scale * scale);
    // Per-ramp segments are padded to the whole capture's FFT length so that every mode shares
    // the protocol's range axis (bin i at i * bin_m).
    const int length = m_derived.fftLength;
    m_plan = FftPlan(length);
    m_time = FftBuffer<float>(static_cast<std::size_t>(length));
    m_freq = FftBuffer<std::complex<float>>(static_cast<std::size_t>(length / 2 + 1));
    m_samples.assign(static_cast<std::size_t>(config.adc.samples), 0.0f);
    initSpectrum(m_spectrum, !perRamp);
    if (perRamp && config.dds.pattern == SweepPattern::Triangle) {
        initSpectrum(m_up, false);
        initSpectrum(m_down, false);
    }
}

void IfProcessor::initSpectrum(Spectrum &s, bool withComplex) const
{
    const auto bins = static_cast<std::size_t>(m_derived.binCount);
    s.db.assign(bins, 0.0f);
    s.power.assign(bins, 0.0f);
    if (withComplex)
        s.bins = std::span<const std::complex<float>>(m_freq.data(), bins);
    s.binM = m_derived.binM;
    s.binHz = m_derived.binHz;
    s.firstBandBin = std::clamp(static_cast<int>(std::ceil(kIfLowEdgeHz / m_derived.binHz)), 1, m_derived.binCount - 2);
    const double top = std::min(kIfHighEdgeHz, m_derived.sampleRateHz / 2.0);
    s.lastBandBin = std::clamp(static_cast<int>(std::floor(top / m_derived.binHz)), s.firstBandBin, m_derived.binCount - 2);
}

const Spectrum &IfProcessor::process(std::span<const std::int16_t> codes)
{
    const std::size_t n = std::min(codes.size(), m_samples.size());
    if (m_perRamp) {
        for (std::size_t i = 0; i < n; ++i)
            m_samples[i] = codes[i];
        std::fill(m_samples.begin() + static_cast<std::ptrdiff_t>(n), m_samples.end(), 0.0f);
        processRamps();
    } else {
        processWhole(codes.first(n));
    }
    return m_spectrum;
}

void IfProcessor::processWhole(std::span<const std::int16_t> codes)
{
    // Conversion, DC removal and window in one pass straight from the ADC codes. A short
    // capture is zero-filled up to the configured length (the rest of the buffer already is).
    const std::size_t n = codes.size();
    const std::int64_t sum = kernels::sum(codes.data(), n);
    const float mean = n ? static_cast<float>(sum) / static_cast<float>(n) : 0.0f;
    float *time = m_time.data();
    kernels::removeDcAndWindow(codes.data(), n, mean, m_window.data(), time);
    std::fill(time + n, time + m_windowLength, 0.0f);
    m_plan.execute(time, m_freq.data());
    kernels::powerAndDb(m_freq.data(), m_spectrum.power.size(), m_powerScale, m_spectrum.power.data(),
                        m_spectrum.db.data());
}

int IfProcessor::averagedRamps() const
{
    return m_perRamp ? std::max(1, rampCount(m_config, m_derived)) : 1;
}

void IfProcessor::processRamps()
{
    const bool triangle = !m_up.db.empty();
    std::fill(m_spectrum.power.begin(), m_spectrum.power.end(), 0.0f);
    if (triangle) {
        std::fill(m_up.power.begin(), m_up.power.end(), 0.0f);
        std::fill(m_down.power.begin(), m_down.power.end(), 0.0f);
    }
    const int ramps = rampCount(m_config, m_derived);
    int upRamps = 0;
    for (int r = 0; r < ramps; ++r) {
        const long start = std::lround(r * m_derived.samplesPerRamp) + m_derived.transitionSamples;
        transformSegment(m_samples.data() + start, m_windowLength);
        accumulatePower(m_spectrum.power);
        if (triangle) // each acquisition starts a fresh cycle with an up-sweep
            accumulatePower(r % 2 == 0 ? m_up.power : m_down.power);
        upRamps += r % 2 == 0;
    }
    auto average = [](Spectrum &s, int count) {
        if (count > 1) {
            const float inv = 1.0f / static_cast<float>(count);
            for (float &p : s.power)
                p *= inv;
        }
        finishDb(s);
    };
    average(m_spectrum, ramps);
    if (triangle) {
        average(m_up, upRamps);
        average(m_down, ramps - upRamps);
    }
}

void IfProcessor::transformSegment(const float *samples, int length)
{
    // DC removal per segment: the AGC and the ADC's mid-scale offset leave a DC level whose
    // leakage would bury the near bins.
    float mean = 0.0f;
    for (int i = 0; i < length; ++i)
        mean += samples[i];
    mean /= static_cast<float>(length);
    float *time = m_time.data();
    const float *w = m_window.data();
    const int windowed = std::min(length, m_windowLength);
    for (int i = 0; i < windowed; ++i)
        time[i] = (samples[i] - mean) * w[i];
    m_plan.execute(time, m_freq.data());
}

void IfProcessor::accumulatePower(std::vector<float> &power)
{
    kernels::addPower(m_freq.data(), power.size(), m_powerScale, power.data());
}

void IfProcessor::finishDb(Spectrum &s)
{
    kernels::powerToDb(s.power.data(), s.db.size(), s.db.data());
}

std::vector<double> IfProcessor::rangeAxis() const
{
    std::vector<double> axis(static_cast<std::size_t>(m_derived.binCount));
    for (std::size_t i = 0; i < axis.size(); ++i)
        axis[i] = static_cast<double>(i) * m_derived.binM;
    return axis;
}

} // namespace radar
