#include "ifsynthesizer.h"

#include "geometry.h"
#include "physics.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace radar::sim {

IfSynthesizer::IfSynthesizer(const RadarConfig &config, const DerivedParams &d)
    : m_receiver(config.adc.divider), m_samples(config.adc.samples), m_divider(config.adc.divider),
      m_sampleRateHz(d.sampleRateHz), m_slopeHzPerS(d.bandwidthHz / d.sweepS), m_startHz(d.startHz),
      m_bandwidthHz(d.bandwidthHz), m_carrierHz(d.carrierHz)
{
    const bool triangle = config.dds.pattern == SweepPattern::Triangle;
    m_triangle = triangle;
    m_samples = std::max(0, m_samples);
    m_fade.assign(static_cast<std::size_t>(m_samples), 1.0);
    // An unvalidated configuration (derive()'s precondition broken) must not crash: without a
    // usable rate or sweep, produce silence.
    if (!(m_sampleRateHz > 0) || !(d.sweepS > 0) || !std::isfinite(m_slopeHzPerS)) {
        m_sampleRateHz = 1.0;
        m_ramps.clear();
        return;
    }
    // Up to the decimated rate: the band's tones and their first aliases; beyond, exact.
    const int entries = static_cast<int>(std::ceil(m_sampleRateHz / kResponseStepHz)) + 2;
    m_response.resize(static_cast<std::size_t>(std::min(entries, 1 << 20)));
    for (std::size_t k = 0; k < m_response.size(); ++k)
        m_response[k] = m_receiver.response(static_cast<double>(k) * kResponseStepHz);
    const int transition = std::max(1, d.transitionSamples);
    for (int n = 0; n < m_samples; ++n) {
        // Output sample n is the mean of raw samples n*D .. n*D+D-1, timed at the first.
        const double t = n / m_sampleRateHz;
        const int ramp = static_cast<int>(std::floor(t / d.sweepS + 1e-12));
        if (m_ramps.empty() || ramp != static_cast<int>(m_ramps.size()) - 1) {
            Ramp r;
            r.first = n;
            r.startS = ramp * d.sweepS;
            r.firstOffsetS = t - r.startS;
            r.rising = !triangle || ramp % 2 == 0;
            m_ramps.push_back(r);
        }
        Ramp &r = m_ramps.back();
        const int inRamp = r.count++;
        if (inRamp < transition)
            m_fade[static_cast<std::size_t>(n)] = (inRamp + 0.5) / (transition + 0.5);
    }
}

std::complex<double> IfSynthesizer::response(double fHz) const
{
    // A real filter chain: the response at -f is the conjugate of the one at f.
    const double x = std::abs(fHz) / kResponseStepHz;
    const auto k = static_cast<std::size_t>(x);
    if (k + 1 >= m_response.size())
        return m_receiver.response(fHz);
    const double t = x - static_cast<double>(k);
    const std::complex<double> r = m_response[k] + t * (m_response[k + 1] - m_response[k]);
    return fHz < 0 ? std::conj(r) : r;
}

IfSynthesizer::Tone IfSynthesizer::tone(const Echo &e, double startS, bool rising) const
{
    const double fD = 2.0 * e.radialSpeedMps * m_carrierHz / kSpeedOfLight;
    const double tau = 2.0 * (e.rangeM - e.radialSpeedMps * startS) / kSpeedOfLight;
    const double f = rising ? m_slopeHzPerS * tau - fD : -m_slopeHzPerS * tau - fD;
    const double phase = 2.0 * kPi * (rising ? m_startHz : m_startHz + m_bandwidthHz) * tau + e.phaseRad;
    Tone t;
    t.w = 2.0 * kPi * f;
    t.start = response(f) * e.amplitude * std::polar(1.0, std::fmod(phase, 2.0 * kPi));
    t.c = std::cos(t.w / m_sampleRateHz);
    t.s = std::sin(t.w / m_sampleRateHz);
    return t;
}

// Adds sum_j re_j to o[i] for i < count while every phasor (re_j, im_j) turns by (c_j, s_j) per
// sample. Built for plain x86-64 and for AVX2 + FMA, picked at load time.
namespace detail {
// Four lanes of doubles (one AVX register, two SSE ones on the plain target).
using Lanes = double __attribute__((vector_size(32)));

// x86-64 only: elsewhere (the module's ARM) the same vector code is compiled once for the
// target, which lowers the lanes to its own registers or to scalars (the same arithmetic).
#if defined(__x86_64__)
#define RADAR_SIM_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define RADAR_SIM_CLONES
#endif
RADAR_SIM_CLONES void rotateAndSum(const double *re, const double *im,
                                                                                const double *c, const double *sn,
                                                                                double *__restrict o, int count)
{
    // Written with explicit vectors: GCC does not vectorise the sixteen recurrences by itself.
    constexpr int kVectors = 4;
    Lanes x[kVectors], y[kVectors], cc[kVectors], ss[kVectors];
    std::memcpy(x, re, sizeof x);
    std::memcpy(y, im, sizeof y);
    std::memcpy(cc, c, sizeof cc);
    std::memcpy(ss, sn, sizeof ss);
    for (int i = 0; i < count; ++i) {
        const Lanes sum = (x[0] + x[1]) + (x[2] + x[3]);
        o[i] += (sum[0] + sum[1]) + (sum[2] + sum[3]);
        for (int q = 0; q < kVectors; ++q) {
            const Lanes next = x[q] * cc[q] - y[q] * ss[q];
            y[q] = x[q] * ss[q] + y[q] * cc[q];
            x[q] = next;
        }
    }
}
} // namespace detail

void IfSynthesizer::synthesize(const std::vector<Echo> &echoes, std::vector<double> &out) const
{
    out.assign(static_cast<std::size_t>(m_samples), 0.0);
    // A static echo is the same tone on every ramp of a direction: its receiver response and
    // rotation are computed once; a mover's tone is recomputed per ramp as its range changes.
    std::vector<Tone> rising(echoes.size()), falling(echoes.size());
    for (std::size_t j = 0; j < echoes.size(); ++j) {
        rising[j] = tone(echoes[j], 0.0, true);
        if (m_triangle)
            falling[j] = tone(echoes[j], 0.0, false);
    }
    // Echoes in groups of sixteen: independent phasor recurrences per sample keep the vector
    // units busy (one recurrence alone is a chain of dependent multiplies; a rough wall brings
    // dozens of diffuse scatterers). Padding has amplitude 0.
    constexpr std::size_t kGroup = 16;
    for (const Ramp &r : m_ramps) {
        double *o = out.data() + r.first;
        for (std::size_t g = 0; g < echoes.size(); g += kGroup) {
            double re[kGroup] = {}, im[kGroup] = {}, c[kGroup], sn[kGroup] = {};
            std::fill(std::begin(c), std::end(c), 1.0);
            for (std::size_t j = 0; j < kGroup && g + j < echoes.size(); ++j) {
                const Echo &e = echoes[g + j];
                const Tone t = e.radialSpeedMps != 0.0 ? tone(e, r.startS, r.rising) : (r.rising ? rising : falling)[g + j];
                const std::complex<double> z = t.start * std::polar(1.0, t.w * r.firstOffsetS);
                re[j] = z.real(), im[j] = z.imag(), c[j] = t.c, sn[j] = t.s;
            }
            detail::rotateAndSum(re, im, c, sn, o, r.count);
        }
    }
    for (std::size_t n = 0; n < out.size(); ++n)
        out[n] *= m_fade[n];
}

void IfSynthesizer::digitise(const std::vector<double> &signal, double noiseFloorDb, NoiseSource &noise,
                             std::vector<std::int16_t> &codes) const
{
    // Per-bin level of white noise of variance s^2 (full scale 1) with N samples, rectangular
    // window, dBFS normalisation: 4 s^2 / N. Thesis configuration: N = 288 at divider 8.
    const double variance = std::pow(10.0, noiseFloorDb / 10.0) * 288.0 / 4.0 * 8.0 / m_divider;
    const double sigma = std::sqrt(variance) * kAdcFullScaleCode;
    codes.resize(signal.size());
    for (std::size_t n = 0; n < signal.size(); ++n) {
        double v = std::nearbyint(signal[n] * kAdcFullScaleCode + sigma * noise.gaussian());
        if (std::isnan(v))
            v = 0.0;
        codes[n] = static_cast<std::int16_t>(std::clamp(v, -static_cast<double>(kAdcFullScaleCode), kAdcFullScaleCode - 1.0));
    }
}

std::complex<double> IfSynthesizer::toneGain(double rangeM) const
{
    return m_receiver.response(m_slopeHzPerS * 2.0 * rangeM / kSpeedOfLight);
}

} // namespace radar::sim
