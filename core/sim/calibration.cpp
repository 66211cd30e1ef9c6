#include "calibration.h"

#include "geometry.h"
#include "ifprocessor.h"
#include "materialsrule.h"

#include <algorithm>
#include <cmath>

namespace radar::sim {
namespace {

constexpr double kReflectorM = characterization::kMaterialsReflectorM;
constexpr double kReferenceRcsDbsm = 10.0;
constexpr double kCalibrationPeakCode = 30000.0; // loud, so the int16 rounding stays ~-80 dB down

// Power spectrum of a noiseless signal as the core computes it for the configuration (whole
// capture or per ramp, window, padding): what the procedure reads, minus the noise.
std::vector<double> corePower(IfProcessor &processor, const std::vector<double> &x, double gain)
{
    std::vector<std::int16_t> codes(x.size());
    for (std::size_t n = 0; n < x.size(); ++n)
        codes[n] = static_cast<std::int16_t>(std::lround(std::clamp(x[n] * gain, -32767.0, 32767.0)));
    const Spectrum &s = processor.process(codes);
    return std::vector<double>(s.power.begin(), s.power.end());
}

// The x >= 0 for which aa x^2 + 2 p x + bb is closest to r2: the power of t R + k S at one bin
// (averaged over ramps in per-ramp mode) is t^2 |R|^2 + 2 t k Re(R S*) + k^2 |S|^2.
double solve(double aa, double p, double bb, double r2)
{
    if (aa <= 0)
        return 0;
    const double disc = p * p - aa * (bb - r2);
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
    const auto [lowBin, highBin] = characterization::reflectorBins(d, kReflectorM);
    const int binSample = characterization::sampleBin(d, sampleDistanceM);
    if (binSample >= lowBin || highBin >= d.binCount - 1 || binSample < 1)
        return f; // not the procedure's geometry in this configuration: nothing to calibrate on
    std::vector<double> reflector, sample;
    synth.synthesize({referenceEcho(EchoKind::Reflector, kReflectorM, EchoModel::pointAmplitude(kReferenceRcsDbsm, kReflectorM), 0.0)},
                     reflector);
    synth.synthesize({referenceEcho(EchoKind::Sample, sampleDistanceM, EchoModel::surfaceAmplitude(sampleDistanceM), kPi)}, sample);
    // |R|^2, |S|^2 and, from the power of a mix of the two, the cross term Re(R S*) at every
    // bin, each through the core's own processing (so per-ramp averaging is included). Each
    // echo gets its own gain, half the code range, so that the weaker of the two is not lost to
    // the int16 rounding of the mix: P(gr R + gs S) = gr^2 |R|^2 + gs^2 |S|^2 + 2 gr gs Re(R S*).
    double peakR = 0, peakS = 0;
    for (std::size_t n = 0; n < reflector.size(); ++n) {
        peakR = std::max(peakR, std::abs(reflector[n]));
        peakS = std::max(peakS, std::abs(sample[n]));
    }
    if (!(peakR > 0) || !(peakS > 0))
        return f;
    const double gr = kCalibrationPeakCode / 2.0 / peakR, gs = kCalibrationPeakCode / 2.0 / peakS;
    std::vector<double> mix(reflector.size());
    for (std::size_t n = 0; n < mix.size(); ++n)
        mix[n] = gr * reflector[n] + gs * sample[n];
    IfProcessor processor(config);
    std::vector<double> pr = corePower(processor, reflector, gr);
    std::vector<double> ps = corePower(processor, sample, gs);
    const std::vector<double> pm = corePower(processor, mix, 1.0);
    std::vector<double> cr(pr.size());
    for (std::size_t i = 0; i < pr.size(); ++i) {
        cr[i] = (pm[i] - pr[i] - ps[i]) / (2.0 * gr * gs);
        pr[i] /= gr * gr;
        ps[i] /= gs * gs;
    }
    const auto cross = [&](int k) { return cr[static_cast<std::size_t>(k)]; };
    const int binReflector = static_cast<int>(std::max_element(pr.begin() + lowBin, pr.begin() + highBin + 1) - pr.begin());
    const auto br = static_cast<std::size_t>(binReflector), bs = static_cast<std::size_t>(binSample);
    const double ref2 = pr[br];
    for (int i = 0; i < model.materialCount(); ++i) {
        const double wantT2 = ref2 * std::pow(10.0, model.material(i).transmittanceDb / 10.0);
        const double wantR2 = ref2 * std::pow(10.0, model.material(i).reflectivityDb / 10.0);
        double t = f.transmit[static_cast<std::size_t>(i)], k = f.reflect[static_cast<std::size_t>(i)];
        // The two equations couple only through the small cross terms: a few rounds converge.
        for (int round = 0; round < 12; ++round) {
            k = solve(ps[bs], t * cross(binSample), t * t * pr[bs], wantR2);
            t = solve(pr[br], k * cross(binReflector), k * k * ps[br], wantT2);
        }
        f.transmit[static_cast<std::size_t>(i)] = std::min(t, 1.0);
        f.reflect[static_cast<std::size_t>(i)] = k;
    }
    return f;
}

} // namespace radar::sim
