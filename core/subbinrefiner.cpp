#include "subbinrefiner.h"

#include "window.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace radar {
namespace {

constexpr int kTablePoints = 129;

// The windowed tone's spectrum at `u` bins from the tone: D(u) = sum_n w[n] exp(j 2 pi u n / M).
std::complex<double> kernel(const std::vector<float> &w, int fftLength, double u)
{
    const double phase = 2.0 * std::numbers::pi * u / fftLength;
    const std::complex<double> step(std::cos(phase), std::sin(phase));
    std::complex<double> rot(1.0, 0.0), sum(0.0, 0.0);
    for (std::size_t n = 0; n < w.size(); ++n) {
        sum += static_cast<double>(w[n]) * rot;
        rot *= step;
        if ((n & 63u) == 63u) // renormalise the phasor recurrence against rounding drift
            rot /= std::abs(rot);
    }
    return sum;
}

} // namespace

SubBinRefiner::SubBinRefiner(WindowKind window, int windowLength, int fftLength, Input input) : m_input(input)
{
    const std::vector<float> w = makeWindow(window, windowLength);
    const double peak = std::abs(kernel(w, fftLength, 0.0));
    m_raw.reserve(kTablePoints);
    for (int i = 0; i < kTablePoints; ++i) {
        // A tone delta bins above bin k: bin k+j sees it at u = delta - j.
        const double delta = -0.5 + static_cast<double>(i) / (kTablePoints - 1);
        const auto below = kernel(w, fftLength, delta + 1.0);
        const auto at = kernel(w, fftLength, delta);
        const auto above = kernel(w, fftLength, delta - 1.0);
        const double raw = input == Input::Complex ? rawComplex(below, at, above)
                                                   : rawPower(std::norm(below), std::norm(at), std::norm(above));
        // Keep the table strictly increasing so the inverse lookup is well defined.
        if (!m_raw.empty() && raw <= m_raw.back())
            continue;
        m_raw.push_back(raw);
        m_offset.push_back(delta);
        m_gainDb.push_back(20.0 * std::log10(peak / std::max(std::abs(at), 1e-300)));
    }
}

double SubBinRefiner::rawComplex(std::complex<double> a, std::complex<double> b, std::complex<double> c)
{
    // Jacobsen: delta = Re[(X[k-1] - X[k+1]) / (2 X[k] - X[k-1] - X[k+1])].
    // Re(num / den) written out: std::complex division guards against overflow at a cost
    // that dominates the refinement, and these values are bounded.
    const std::complex<double> num = a - c, den = 2.0 * b - a - c;
    const double norm = std::norm(den);
    if (norm == 0.0)
        return 0.0;
    return (num.real() * den.real() + num.imag() * den.imag()) / norm;
}

double SubBinRefiner::rawPower(double a, double b, double c)
{
    // Vertex of the parabola through the log-powers of the three bins.
    const double la = std::log(std::max(a, 1e-300)), lb = std::log(std::max(b, 1e-300)),
                 lc = std::log(std::max(c, 1e-300));
    const double den = la - 2.0 * lb + lc;
    if (den == 0.0)
        return 0.0;
    return 0.5 * (la - lc) / den;
}

SubBinRefiner::Result SubBinRefiner::lookup(double raw) const
{
    if (m_raw.size() < 2 || !std::isfinite(raw))
        return {};
    if (raw <= m_raw.front())
        return {m_offset.front(), m_gainDb.front()};
    if (raw >= m_raw.back())
        return {m_offset.back(), m_gainDb.back()};
    const auto hi = static_cast<std::size_t>(std::upper_bound(m_raw.begin(), m_raw.end(), raw) - m_raw.begin());
    const std::size_t lo = hi - 1;
    const double f = (raw - m_raw[lo]) / (m_raw[hi] - m_raw[lo]);
    return {m_offset[lo] + f * (m_offset[hi] - m_offset[lo]), m_gainDb[lo] + f * (m_gainDb[hi] - m_gainDb[lo])};
}

SubBinRefiner::Result SubBinRefiner::refineComplex(std::span<const std::complex<float>> bins, int k) const
{
    const auto at = [&](int i) { return std::complex<double>(bins[static_cast<std::size_t>(i)]); };
    return lookup(rawComplex(at(k - 1), at(k), at(k + 1)));
}

SubBinRefiner::Result SubBinRefiner::refinePower(const std::vector<float> &power, int k) const
{
    const auto at = [&](int i) { return static_cast<double>(power[static_cast<std::size_t>(i)]); };
    return lookup(rawPower(at(k - 1), at(k), at(k + 1)));
}

} // namespace radar
