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
    buildUniformTable();
}

void SubBinRefiner::buildUniformTable()
{
    // Resample the calibration on a uniform grid of raw values, so that a lookup per target is
    // an index computation instead of a binary search.
    if (m_raw.size() < 2)
        return;
    m_rawStart = m_raw.front();
    m_rawStep = (m_raw.back() - m_raw.front()) / (kUniformPoints - 1);
    m_uniform.resize(kUniformPoints);
    std::size_t hi = 1;
    for (int i = 0; i < kUniformPoints; ++i) {
        const double raw = i == kUniformPoints - 1 ? m_raw.back() : m_rawStart + i * m_rawStep;
        while (hi + 1 < m_raw.size() && m_raw[hi] < raw)
            ++hi;
        const double f = std::clamp((raw - m_raw[hi - 1]) / (m_raw[hi] - m_raw[hi - 1]), 0.0, 1.0);
        m_uniform[i] = {m_offset[hi - 1] + f * (m_offset[hi] - m_offset[hi - 1]),
                        m_gainDb[hi - 1] + f * (m_gainDb[hi] - m_gainDb[hi - 1])};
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
    if (m_uniform.empty() || !std::isfinite(raw))
        return {};
    const double position = std::clamp((raw - m_rawStart) / m_rawStep, 0.0, kUniformPoints - 1.0);
    const auto i = std::min(static_cast<int>(position), kUniformPoints - 2);
    const double f = position - i;
    const Result &a = m_uniform[i], &b = m_uniform[i + 1];
    return {a.offset + f * (b.offset - a.offset), a.levelGainDb + f * (b.levelGainDb - a.levelGainDb)};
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
