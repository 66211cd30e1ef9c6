#include "beampattern.h"

#include "geometry.h"

#include <cmath>

namespace radar::sim {
namespace {

constexpr double kAzimuthFloor = 1e-5;   // -50 dB: beyond the main lobe, reflections still leak
constexpr double kElevationFloor = 1e-3; // -30 dB at the lambda nulls and outside the lobes
constexpr double kGaussianFloor = 1e-4;

const BeamPattern::Lobe kLambda[] = {
    {-31.0, -20.0, -4.5}, {-20.0, -9.0, -1.0}, {-9.0, 9.0, 0.0}, {9.0, 20.0, -1.0}, {20.0, 31.0, -4.5},
};

// exp(-k a^2) is half power at a = w/2: k = ln 2 / (w/2)^2.
double gaussianK(double hpbwDeg)
{
    const double half = degToRad(hpbwDeg) / 2.0;
    return std::log(2.0) / (half * half);
}

} // namespace

const BeamPattern::Lobe *BeamPattern::lambdaLobes(int &count)
{
    count = static_cast<int>(std::size(kLambda));
    return kLambda;
}

BeamPattern::BeamPattern(const SensorSpec &sensor)
    : m_azK(gaussianK(sensor.azimuthHpbwDeg)), m_elK(gaussianK(sensor.elevationHpbwDeg)), m_lambda(sensor.lambdaElevation)
{
}

double BeamPattern::azimuthGain(double offsetRad) const
{
    const double a = std::abs(wrapPi(offsetRad));
    if (a > kPi / 2.0)
        return 0.0; // the antenna's back is shielded
    return std::max(std::exp(-m_azK * a * a), kAzimuthFloor);
}

double BeamPattern::elevationGain(double offsetRad) const
{
    if (!m_lambda)
        return std::max(std::exp(-m_elK * offsetRad * offsetRad), kGaussianFloor);
    const double e = radToDeg(offsetRad);
    for (const Lobe &lobe : kLambda) {
        if (e < lobe.fromDeg || e > lobe.toDeg)
            continue;
        const double s = std::sin(kPi * (e - lobe.fromDeg) / (lobe.toDeg - lobe.fromDeg));
        return std::max(std::pow(10.0, lobe.levelDb / 10.0) * s * s, kElevationFloor);
    }
    return kElevationFloor;
}

} // namespace radar::sim
