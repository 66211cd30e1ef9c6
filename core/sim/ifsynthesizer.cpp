#include "ifsynthesizer.h"

#include "geometry.h"
#include "physics.h"

#include <algorithm>
#include <cmath>

namespace radar::sim {

IfSynthesizer::IfSynthesizer(const RadarConfig &config, const DerivedParams &d)
    : m_receiver(config.adc.divider), m_samples(config.adc.samples), m_divider(config.adc.divider),
      m_sampleRateHz(d.sampleRateHz), m_slopeHzPerS(d.bandwidthHz / d.sweepS), m_startHz(d.startHz),
      m_bandwidthHz(d.bandwidthHz), m_carrierHz(d.carrierHz)
{
    const bool triangle = config.dds.pattern == SweepPattern::Triangle;
    m_fade.assign(static_cast<std::size_t>(m_samples), 1.0);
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

void IfSynthesizer::addEcho(const Echo &e, std::vector<double> &out) const
{
    const double fD = 2.0 * e.radialSpeedMps * m_carrierHz / kSpeedOfLight;
    std::complex<double> gain;
    double lastF = 1e300;
    for (const Ramp &r : m_ramps) {
        const double range = e.rangeM - e.radialSpeedMps * r.startS;
        const double tau = 2.0 * range / kSpeedOfLight;
        const double f = r.rising ? m_slopeHzPerS * tau - fD : -m_slopeHzPerS * tau - fD;
        const double phase = 2.0 * kPi * (r.rising ? m_startHz : m_startHz + m_bandwidthHz) * tau + e.phaseRad;
        if (f != lastF) {
            gain = m_receiver.response(f) * e.amplitude;
            lastF = f;
        }
        const double w = 2.0 * kPi * f;
        std::complex<double> z = gain * std::polar(1.0, std::fmod(phase + w * r.firstOffsetS, 2.0 * kPi));
        const std::complex<double> step = std::polar(1.0, w / m_sampleRateHz);
        double *o = out.data() + r.first;
        for (int i = 0; i < r.count; ++i) {
            o[i] += z.real();
            z *= step;
        }
    }
}

void IfSynthesizer::synthesize(const std::vector<Echo> &echoes, std::vector<double> &out) const
{
    out.assign(static_cast<std::size_t>(m_samples), 0.0);
    for (const Echo &e : echoes)
        addEcho(e, out);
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
        const double v = std::nearbyint(signal[n] * kAdcFullScaleCode + sigma * noise.gaussian());
        codes[n] = static_cast<std::int16_t>(std::clamp(v, -static_cast<double>(kAdcFullScaleCode), kAdcFullScaleCode - 1.0));
    }
}

std::complex<double> IfSynthesizer::toneGain(double rangeM) const
{
    return m_receiver.response(m_slopeHzPerS * 2.0 * rangeM / kSpeedOfLight);
}

} // namespace radar::sim
