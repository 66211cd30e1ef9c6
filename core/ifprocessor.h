#pragma once
// IF processing of one capture: DC removal, window, zero padding, FFTW real-to-complex
// transform, power and dB. Whole-capture (the thesis' way) or per ramp with the invalid
// transition at each ramp start dropped and the ramps' power averaged incoherently. For the
// triangle pattern, per-ramp mode keeps up- and down-sweep spectra apart as well.
// Everything is allocated in the constructor; process() allocates nothing.

#include "derivedparams.h"
#include "fftplan.h"
#include "radarconfig.h"
#include "spectrum.h"

#include <cstdint>
#include <span>
#include <vector>

namespace radar {

class IfProcessor {
public:
    explicit IfProcessor(const RadarConfig &config);

    // `codes` holds the capture's samples (config.adc.samples of them; fewer are zero-filled,
    // more are ignored). Returns the spectrum, valid until the next call.
    const Spectrum &process(std::span<const std::int16_t> codes);

    // Triangle pattern in per-ramp mode: the up- and down-sweep averages of the last process().
    // Empty spectra otherwise.
    const Spectrum &upSweep() const { return m_up; }
    const Spectrum &downSweep() const { return m_down; }

    const RadarConfig &config() const { return m_config; }
    const DerivedParams &derived() const { return m_derived; }
    int windowLength() const { return m_windowLength; } // samples the window spans
    bool perRamp() const { return m_perRamp; }            // per-ramp mode in effect
    int averagedRamps() const;                           // power spectra averaged per bin (1 whole)
    std::vector<double> rangeAxis() const;               // metres per bin

private:
    void processWhole(std::span<const std::int16_t> codes);
    void processRamps();
    void transformSegment(const float *samples, int length);
    void accumulatePower(std::vector<float> &power);
    static void finishDb(Spectrum &s);
    void initSpectrum(Spectrum &s, bool withComplex) const;

    RadarConfig m_config;
    DerivedParams m_derived;
    bool m_perRamp = false;
    int m_windowLength = 0;
    std::vector<float> m_window;
    float m_powerScale = 0;    // normalises |X|^2 to full-scale power
    FftPlan m_plan;
    FftBuffer<float> m_time;   // fftLength real samples
    FftBuffer<std::complex<float>> m_freq; // binCount complex bins
    std::vector<float> m_samples; // per-ramp mode: the capture as float
    Spectrum m_spectrum;
    Spectrum m_up;
    Spectrum m_down;
};

} // namespace radar
