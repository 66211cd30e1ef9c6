#include "receiver.h"

#include "derivedparams.h"
#include "geometry.h"
#include "physics.h"

#include <algorithm>
#include <cmath>

namespace radar::sim {
namespace {

constexpr double kAgcKneeHz = 10000.0; // 40 dB above the 1 kHz edge at +40 dB/decade
constexpr double kReferenceLevel = 0.1; // -20 dBFS

std::complex<double> butterworth2(std::complex<double> s, double cornerHz, bool highPass)
{
    const double w = 2.0 * kPi * cornerHz;
    const std::complex<double> den = s * s + std::sqrt(2.0) * w * s + w * w;
    return highPass ? s * s / den : std::complex<double>(w * w) / den;
}

} // namespace

Receiver::Receiver(int divider) : m_divider(std::max(1, divider)) {}

std::complex<double> Receiver::bandPass(double fHz) const
{
    const std::complex<double> s(0.0, 2.0 * kPi * fHz);
    if (fHz == 0.0)
        return 0.0;
    return butterworth2(s, kIfLowEdgeHz, true) * butterworth2(s, kIfHighEdgeHz, false);
}

double Receiver::agcGain(double fHz) const
{
    const double ratio = std::clamp(std::abs(fHz) / kIfLowEdgeHz, 1.0, kAgcKneeHz / kIfLowEdgeHz);
    return ratio * ratio;
}

std::complex<double> Receiver::decimation(double fHz) const
{
    // Geometric sum of D phasors exp(i x j), x = 2 pi f / fraw.
    const double x = 2.0 * kPi * fHz / kAdcRateHz;
    if (std::abs(x) < 1e-12)
        return 1.0;
    const std::complex<double> num = 1.0 - std::polar(1.0, x * m_divider);
    const std::complex<double> den = 1.0 - std::polar(1.0, x);
    return num / (den * static_cast<double>(m_divider));
}

double Receiver::radarConstant()
{
    static const double k = [] {
        const RadarConfig thesis;
        const DerivedParams d = derive(thesis);
        const double rangeM = 5.0, rcs = 10.0;
        const double f = rangeM / d.rangePerHzM;
        const double response = std::abs(Receiver(thesis.adc.divider).response(f));
        return kReferenceLevel * rangeM * rangeM / (std::sqrt(rcs) * response);
    }();
    return k;
}

} // namespace radar::sim
