#pragma once
// The module's receive chain between the mixer and the decimated ADC codes, as the complex
// gain it applies to a tone of IF frequency f (negative for a falling tone):
//  - the 1-32 kHz IF band-pass: a 2nd-order Butterworth high-pass at 1 kHz times a 2nd-order
//    Butterworth low-pass at 32 kHz (a real response with phase, -3 dB at the edges);
//  - the "AGC": modelled as a fixed range-compensating IF gain, +40 dB/decade (amplitude ~ f^2,
//    undoing the R^-4 spreading of point targets) from 1 kHz and limited to the module's 40 dB
//    span (reached at 10 kHz). It depends on frequency only, never on the signal: a gain that
//    followed the echo level would erase exactly what the characterization procedures measure
//    (beam pattern, transmittance, reflectivity, all ratios at a fixed range);
//  - decimation by the divider the way the server does it: each output sample is the mean of
//    `divider` consecutive raw 590 ksps samples, i.e. the tone times the Dirichlet kernel
//    (1/D) sum_j exp(i 2 pi f j / 590 kHz), with the output timed at the group's first sample.

#include <complex>

namespace radar::sim {

class Receiver {
public:
    Receiver() = default;
    explicit Receiver(int divider);

    std::complex<double> bandPass(double fHz) const;
    double agcGain(double fHz) const;            // amplitude gain, 1 .. 100
    std::complex<double> decimation(double fHz) const;
    std::complex<double> response(double fHz) const { return bandPass(fHz) * agcGain(fHz) * decimation(fHz); }

    // Amplitude (full scale = 1) of a point echo of 1 m^2 at 1 m before the receiver: chosen so
    // that the reference corner reflector (10 dBsm) at 5 m on boresight reads -20 dBFS with the
    // thesis configuration (Table 4.1), leaving headroom for several strong echoes.
    static double radarConstant();

private:
    int m_divider = 8;
};

} // namespace radar::sim
