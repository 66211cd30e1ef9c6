#pragma once
// The IF signal of one acquisition for one configuration: one fresh modulation cycle from t = 0,
// ramps of duration T (saw: all rising; triangle: rising and falling alternately), each echo a
// tone per ramp:
//   rising:  f = S tau - f_D,  phase 2 pi f_start tau          (S = BW / T, tau = 2 R / c)
//   falling: f = -S tau - f_D, phase 2 pi (f_start + BW) tau
// with f_D = 2 v f_c / c (v > 0 approaching) and tau taken at the ramp's start as a mover moves.
// The phase makes two scatterers a few mm apart interfere with a lambda/2 period (thesis 6.3.1).
// Each tone passes the receiver's complex response at its frequency (receiver.h); samples are
// produced directly at the decimated rate with a phasor recurrence (no per-sample sin/cos).
// The first DerivedParams::transitionSamples of every ramp are the invalid transition: the
// filters settle after the DDS flyback, modelled as the signal fading in over those samples.
// Noise: white, its level on the dBFS spectrum (rectangular window) is sensor.noise_floor_db
// with the thesis configuration; it is a fixed density at the raw ADC, so a different divider or
// capture length shows the usual processing gain. Quantisation: 12-bit signed codes, clipped.

#include "derivedparams.h"
#include "echo.h"
#include "noisesource.h"
#include "radarconfig.h"
#include "receiver.h"

#include <cstdint>
#include <vector>

namespace radar::sim {

class IfSynthesizer {
public:
    IfSynthesizer() = default;
    IfSynthesizer(const RadarConfig &config, const DerivedParams &derived);

    // Noiseless analogue signal, full scale = 1, config.adc.samples values.
    void synthesize(const std::vector<Echo> &echoes, std::vector<double> &out) const;
    // Adds noise of the given floor and quantises.
    void digitise(const std::vector<double> &signal, double noiseFloorDb, NoiseSource &noise, std::vector<std::int16_t> &codes) const;
    // Complex gain from an echo's amplitude to its tone as it reaches the ADC, on the first
    // rising ramp (for the ground truth's expected levels).
    std::complex<double> toneGain(double rangeM) const;
    const Receiver &receiver() const { return m_receiver; }

private:
    struct Ramp {
        int first = 0, count = 0;
        double startS = 0;
        double firstOffsetS = 0; // first sample's time after the ramp start
        bool rising = true;
    };
    struct Tone {
        std::complex<double> start; // at the ramp's start, after the receiver
        double w = 0;               // angular frequency, rad/s
        double c = 1, s = 0;        // rotation per output sample
    };
    Tone tone(const Echo &echo, double rampStartS, bool rising) const;
    // The receiver's response, from a table at kResponseStepHz interpolated linearly: a scene's
    // rough walls bring dozens of tones per acquisition. Relative error (measured) below 3e-5
    // from 1 to 64 kHz, below 3e-4 up to the table's end; larger only under 200 Hz, where the
    // high-pass leaves almost nothing (0.16 m, far inside the 0.8 m band edge).
    std::complex<double> response(double fHz) const;

    static constexpr double kResponseStepHz = 5.0;
    std::vector<std::complex<double>> m_response; // at k * kResponseStepHz, k >= 0

    Receiver m_receiver;
    std::vector<Ramp> m_ramps;
    std::vector<double> m_fade; // per sample: 1, or the transition's fade-in weight
    int m_samples = 0;
    int m_divider = 1;
    bool m_triangle = false;
    double m_sampleRateHz = 0, m_slopeHzPerS = 0, m_startHz = 0, m_bandwidthHz = 0, m_carrierHz = 0;
};

} // namespace radar::sim
