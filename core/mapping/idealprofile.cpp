#include "idealprofile.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace radar::mapping {

IdealProfiler::IdealProfiler(GroundTruth truth, IdealProfileOptions options)
    : m_truth(std::move(truth)), m_o(options), m_rng(options.seed)
{
}

void IdealProfiler::castRay(double x, double y, double angle, double gainLin, std::vector<double> &power)
{
    const double dx = std::cos(angle), dy = std::sin(angle);
    m_hits.clear();
    for (const Surface &s : m_truth) {
        const double ex = s.bx - s.ax, ey = s.by - s.ay;
        const double den = dx * ey - dy * ex;
        if (std::abs(den) < 1e-12)
            continue;
        const double wx = s.ax - x, wy = s.ay - y;
        const double t = (wx * ey - wy * ex) / den;   // along the ray
        const double u = (wx * dy - wy * dx) / den;   // along the surface
        if (t <= 1e-6 || u < 0 || u > 1)
            continue;
        const double len = std::hypot(ex, ey);
        m_hits.push_back({t, &s, std::abs((dx * ey - dy * ex) / len)});
    }
    std::sort(m_hits.begin(), m_hits.end(), [](const Hit &a, const Hit &b) { return a.d < b.d; });
    double throughDb = 0;
    const double maxRange = m_o.binM * (m_o.bins - 1);
    for (const Hit &h : m_hits) {
        if (h.d > maxRange || throughDb < -60)
            break;
        const double incidenceDeg = std::acos(std::min(1.0, h.cosIncidence)) * 180.0 / std::numbers::pi;
        const double half = h.s->visibilityDeg / 2;
        const double specDb = std::max(h.s->diffuseDb, -3.0 * (incidenceDeg / half) * (incidenceDeg / half));
        const double db = m_o.levelAt1mDb - 20.0 * std::log10(std::max(h.d, 0.1)) + h.s->reflectivityDb + specDb + throughDb;
        const double p = gainLin * std::pow(10.0, db / 10.0);
        const double f = h.d / m_o.binM;
        // The rectangular window's sinc^2 leakage over the whole profile (a cut-off tail would
        // look like a target): sin^2(pi (i - f)) = sin^2(pi f) for every integer i.
        const double s2 = std::pow(std::sin(std::numbers::pi * f), 2);
        for (int i = 0; i < m_o.bins; ++i) {
            const double x = std::numbers::pi * (i - f);
            power[i] += std::abs(x) < 1e-6 ? p : p * s2 / (x * x);
        }
        throughDb += h.s->transmittanceDb;
    }
}

std::vector<float> IdealProfiler::profile(const SensorPose &pose)
{
    std::vector<double> power(m_o.bins, 0.0);
    const double heading = pose.headingDeg * std::numbers::pi / 180.0;
    const double half = m_o.beamWidthDeg / 2;
    // Rays over twice the beam width, weighted by the two-way pattern (-3 dB at +-half width)
    // and normalised so a surface filling the beam reads its own level.
    double norm = 0;
    for (double a = -2 * half; a <= 2 * half + 1e-9; a += m_o.rayStepDeg)
        norm += std::pow(10.0, -0.3 * (a / half) * (a / half));
    for (double a = -2 * half; a <= 2 * half + 1e-9; a += m_o.rayStepDeg) {
        const double g = std::pow(10.0, -0.3 * (a / half) * (a / half)) / norm;
        castRay(pose.x, pose.y, heading + a * std::numbers::pi / 180.0, g, power);
    }
    std::normal_distribution<double> jitter(0.0, m_o.jitterDb > 0 ? m_o.jitterDb : 1.0);
    const double noise = std::pow(10.0, m_o.noiseFloorDb / 10.0);
    std::vector<float> db(m_o.bins);
    for (int i = 0; i < m_o.bins; ++i)
        db[i] = static_cast<float>(10.0 * std::log10(noise + power[i]) + (m_o.jitterDb > 0 ? jitter(m_rng) : 0.0));
    return db;
}

Measurement IdealProfiler::measure(const SensorPose &pose)
{
    Measurement m;
    m.pose = pose;
    m.db = profile(pose);
    m.binM = m_o.binM;
    return m;
}

} // namespace radar::mapping
