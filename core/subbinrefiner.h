#pragma once
// Sub-bin refinement of a spectral peak. Whole-capture spectra use Jacobsen's estimator on the
// complex bins, Re[(X[k-1] - X[k+1]) / (2X[k] - X[k-1] - X[k+1])]; averaged power spectra use
// the parabola through the log-magnitudes. Both are biased by the window and the zero padding,
// so the estimator's raw output is mapped through a correction table calibrated once per
// (window, window length, FFT length) on noiseless tones; a second table gives the scalloping
// loss at the refined offset, so the level is that of the peak itself.

#include "radarconfig.h"

#include <complex>
#include <span>
#include <vector>

namespace radar {

class SubBinRefiner {
public:
    enum class Input { Complex, Power };

    SubBinRefiner() = default;
    SubBinRefiner(WindowKind window, int windowLength, int fftLength, Input input);

    struct Result {
        double offset = 0;       // in bins, in [-0.5, 0.5]
        double levelGainDb = 0;  // add to the peak bin's level
    };
    // k must have neighbours: 1 <= k <= size-2.
    Result refineComplex(std::span<const std::complex<float>> bins, int k) const;
    Result refinePower(const std::vector<float> &power, int k) const;
    Input input() const { return m_input; }

private:
    static double rawComplex(std::complex<double> a, std::complex<double> b, std::complex<double> c);
    static double rawPower(double a, double b, double c);
    Result lookup(double raw) const;
    void buildUniformTable();

    static constexpr int kUniformPoints = 1024;

    Input m_input = Input::Complex;
    std::vector<double> m_raw;     // raw estimator output, increasing
    std::vector<double> m_offset;  // true offsets for m_raw
    std::vector<double> m_gainDb;  // scalloping correction for m_offset
    double m_rawStart = 0, m_rawStep = 1;
    std::vector<Result> m_uniform; // the calibration on a uniform grid of raw values
};

} // namespace radar
