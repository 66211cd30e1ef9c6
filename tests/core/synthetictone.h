#pragma once
// Synthetic ADC captures for the DSP tests: sums of sines at known frequencies plus Gaussian
// noise, rounded to signed 12-bit codes as the ADC would deliver them.

#include <cstdint>
#include <random>
#include <vector>

namespace radar::test {

struct Tone {
    double frequencyHz = 0;
    double amplitude = 0; // codes
    double phase = 0;     // radians
};

std::vector<std::int16_t> makeCapture(int samples, double sampleRateHz, const std::vector<Tone> &tones,
                                      double noiseSigma, std::mt19937 &rng);

// Cramer-Rao bound on the frequency of one real sinusoid in white Gaussian noise, in bins of an
// N-point DFT: sqrt(12 / (SNR N (N^2 - 1))) * N / (2 pi), SNR = A^2 / (2 sigma^2).
double frequencyCrbBins(int samples, double snrLinear);

} // namespace radar::test
