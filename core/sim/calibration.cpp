#include "calibration.h"

#include "geometry.h"
#include "physics.h"
#include "window.h"

#include <cmath>
#include <complex>
#include <numeric>

namespace radar::sim {
namespace {

constexpr double kReflectorM = 5.0;
constexpr double kReferenceRcsDbsm = 10.0;

using Complex = std::complex<double>;

// The core's whole-capture bin: DC removed, windowed, zero padded to fftLength.
Complex dftBin(const std::vector<double> &x, const std::vector<float> &window, int fftLength, int bin)
{
    const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
    Complex sum = 0, z = 1;
    const Complex step = std::polar(1.0, -2.0 * kPi * bin / fftLength);
    for (std::size_t n = 0; n < x.size(); ++n) {
        sum += (x[n] - mean) * static_cast<double>(window[n]) * z;
        z *= step;
    }
    return sum;
}

// The x >= 0 for which |a x + b| is closest to r.
double solve(Complex a, Complex b, double r)
{
    const double aa = std::norm(a);
    if (aa <= 0)
        return 0;
    const double p = std::real(a * std::conj(b));
    const double disc = p * p - aa * (std::norm(b) - r * r);
    if (disc < 0)
        return std::max(0.0, -p / aa);
    return std::max(0.0, (-p + std::sqrt(disc)) / aa);
}

Echo referenceEcho(EchoKind kind, double rangeM, double amplitude, double phase)
{
    Echo e;
    e.kind = kind;
    e.rangeM = rangeM;
    e.amplitude = amplitude;
    e.phaseRad = phase;
    return e;
}

} // namespace

std::pair<int, int> reflectorBins(const DerivedParams &d)
{
    const double half = kSpeedOfLight / (4.0 * d.bandwidthHz) + d.binM / 2.0;
    return {d.binOfRange(kReflectorM - half), d.binOfRange(kReflectorM + half)};
}

MaterialFactors nominalFactors(const EchoModel &model)
{
    MaterialFactors f;
    for (int i = 0; i < model.materialCount(); ++i) {
        f.reflect.push_back(std::pow(10.0, model.material(i).reflectivityDb / 20.0));
        f.transmit.push_back(std::pow(10.0, model.material(i).transmittanceDb / 20.0));
    }
    return f;
}

MaterialFactors calibrateMaterials(const EchoModel &model, double sampleDistanceM, const RadarConfig &config,
                                   const DerivedParams &d, const IfSynthesizer &synth)
{
    MaterialFactors f = nominalFactors(model);
    const auto [lowBin, highBin] = reflectorBins(d);
    const int binSample = d.binOfRange(sampleDistanceM);
    if (binSample >= lowBin || highBin >= d.binCount - 1 || binSample < 1)
        return f; // not the procedure's geometry in this configuration: nothing to calibrate on
    std::vector<double> reflector, sample;
    synth.synthesize({referenceEcho(EchoKind::Reflector, kReflectorM, EchoModel::pointAmplitude(kReferenceRcsDbsm, kReflectorM), 0.0)},
                     reflector);
    synth.synthesize({referenceEcho(EchoKind::Sample, sampleDistanceM, EchoModel::surfaceAmplitude(sampleDistanceM), kPi)}, sample);
    const std::vector<float> window = makeWindow(config.processing.window, config.adc.samples);
    int binReflector = lowBin;
    for (int k = lowBin; k <= highBin; ++k)
        if (std::abs(dftBin(reflector, window, d.fftLength, k)) > std::abs(dftBin(reflector, window, d.fftLength, binReflector)))
            binReflector = k;
    const Complex r0 = dftBin(reflector, window, d.fftLength, binReflector);
    const Complex leak = dftBin(reflector, window, d.fftLength, binSample);
    const Complex s5 = dftBin(sample, window, d.fftLength, binReflector);
    const Complex s3 = dftBin(sample, window, d.fftLength, binSample);
    const double ref = std::abs(r0);
    for (int i = 0; i < model.materialCount(); ++i) {
        const double wantT = ref * std::pow(10.0, model.material(i).transmittanceDb / 20.0);
        const double wantR = ref * std::pow(10.0, model.material(i).reflectivityDb / 20.0);
        double t = f.transmit[static_cast<std::size_t>(i)], k = f.reflect[static_cast<std::size_t>(i)];
        // The two equations couple only through the small cross terms: a few rounds converge.
        for (int round = 0; round < 12; ++round) {
            k = solve(s3, leak * t, wantR);
            t = solve(r0, s5 * k, wantT);
        }
        f.transmit[static_cast<std::size_t>(i)] = std::min(t, 1.0);
        f.reflect[static_cast<std::size_t>(i)] = k;
    }
    return f;
}

} // namespace radar::sim
