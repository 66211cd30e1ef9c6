#pragma once
// The result of processing one capture: the range profile in dBFS plus what the detectors and
// the sub-bin refinement need. Buffers are sized once per configuration and reused per frame.

#include <complex>
#include <span>
#include <vector>

namespace radar {

struct Spectrum {
    // Level of each bin in dB relative to ADC full scale: a full-scale sine at a bin centre
    // reads 0 dB whatever the window and padding. Bin i is at range i * binM.
    std::vector<float> db;
    // Linear power, same normalisation (10 log10(power) == db); the CFAR works on it.
    std::vector<float> power;
    // Complex spectrum of the whole capture (whole-capture mode only, else empty), a view of
    // the processor's FFT output: the Jacobsen estimator uses it.
    std::span<const std::complex<float>> bins;
    double binM = 0;
    double binHz = 0;
    int firstBandBin = 0;  // first bin at or above the 1 kHz edge
    int lastBandBin = 0;   // last bin at or below the 32 kHz edge / Nyquist
};

} // namespace radar
