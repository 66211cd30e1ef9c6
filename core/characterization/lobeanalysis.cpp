#include "lobeanalysis.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace radar::characterization {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::size_t peakIndex(const std::vector<double> &levels)
{
    return static_cast<std::size_t>(std::max_element(levels.begin(), levels.end()) - levels.begin());
}

// The main lobe's extent: from the peak outwards while the level stays above half power, then
// on down to the first local minimum. Ripple above half power (noise on the lobe's top) does
// not end it.
void mainLobe(const std::vector<double> &levels, std::size_t peak, std::size_t &first, std::size_t &last)
{
    const double half = levels[peak] - kHalfPowerDb;
    first = peak;
    while (first > 0 && levels[first - 1] >= half)
        --first;
    while (first > 0 && levels[first - 1] <= levels[first])
        --first;
    last = peak;
    while (last + 1 < levels.size() && levels[last + 1] >= half)
        ++last;
    while (last + 1 < levels.size() && levels[last + 1] <= levels[last])
        ++last;
}

// The nodes around the peak, contiguous, within spanDb of it.
void lobeTop(const std::vector<double> &levels, std::size_t peak, double spanDb, std::size_t &first, std::size_t &last)
{
    const double floor = levels[peak] - spanDb;
    first = last = peak;
    while (first > 0 && levels[first - 1] >= floor)
        --first;
    while (last + 1 < levels.size() && levels[last + 1] >= floor)
        ++last;
}

} // namespace

void halfPowerCrossings(const std::vector<double> &a, const std::vector<double> &l, double &leftDeg, double &rightDeg)
{
    leftDeg = rightDeg = kNaN;
    if (l.empty() || a.size() != l.size())
        return;
    const std::size_t i0 = peakIndex(l);
    const double target = l[i0] - kHalfPowerDb;
    for (std::size_t i = i0; i > 0; --i) {
        if (l[i - 1] < target) {
            leftDeg = a[i - 1] + (a[i] - a[i - 1]) * (target - l[i - 1]) / (l[i] - l[i - 1]);
            break;
        }
    }
    for (std::size_t i = i0; i + 1 < l.size(); ++i) {
        if (l[i + 1] < target) {
            rightDeg = a[i] + (a[i + 1] - a[i]) * (l[i] - target) / (l[i] - l[i + 1]);
            break;
        }
    }
}

double halfPowerWidth(const std::vector<double> &anglesDeg, const std::vector<double> &levelsDb)
{
    double left = 0, right = 0;
    halfPowerCrossings(anglesDeg, levelsDb, left, right);
    return right - left; // NaN when either is
}

std::vector<Sidelobe> findSidelobes(const std::vector<double> &a, const std::vector<double> &l)
{
    std::vector<Sidelobe> lobes;
    if (l.size() < 3 || a.size() != l.size())
        return lobes;
    const std::size_t peak = peakIndex(l);
    std::size_t first = 0, last = 0;
    mainLobe(l, peak, first, last);
    const double top = l[peak];
    for (std::size_t i = 1; i + 1 < l.size(); ++i) {
        if (i >= first && i <= last)
            continue;
        if (!(l[i] > l[i - 1] && l[i] >= l[i + 1]))
            continue;
        // Prominence: the higher of the lowest points between this maximum and the next higher
        // ground on each side (or the scan's end).
        double leftMin = l[i], rightMin = l[i];
        for (std::size_t j = i; j > 0 && l[j - 1] <= l[i]; --j)
            leftMin = std::min(leftMin, l[j - 1]);
        for (std::size_t j = i; j + 1 < l.size() && l[j + 1] <= l[i]; ++j)
            rightMin = std::min(rightMin, l[j + 1]);
        const double prominence = l[i] - std::max(leftMin, rightMin);
        if (prominence >= kSidelobeProminenceDb && l[i] - top >= kSidelobeFloorDb)
            lobes.push_back({a[i], l[i] - top});
    }
    std::sort(lobes.begin(), lobes.end(), [](const Sidelobe &x, const Sidelobe &y) { return x.levelDb > y.levelDb; });
    return lobes;
}

GaussianFit fitGaussianLobe(const std::vector<double> &a, const std::vector<double> &l, double spanDb)
{
    GaussianFit fit;
    if (l.size() < 3 || a.size() != l.size())
        return fit;
    const std::size_t peak = peakIndex(l);
    std::size_t first = 0, last = 0;
    lobeTop(l, peak, spanDb, first, last);
    std::vector<std::size_t> use;
    for (std::size_t i = first; i <= last; ++i)
        use.push_back(i);
    if (use.size() < 3)
        return fit;
    // Centred on the peak's angle so the normal equations stay well conditioned.
    const double x0 = a[peak];
    Eigen::MatrixXd m(static_cast<Eigen::Index>(use.size()), 3);
    Eigen::VectorXd y(static_cast<Eigen::Index>(use.size()));
    for (std::size_t r = 0; r < use.size(); ++r) {
        const double x = a[use[r]] - x0;
        m.row(static_cast<Eigen::Index>(r)) << 1.0, x, x * x;
        y(static_cast<Eigen::Index>(r)) = l[use[r]];
    }
    const Eigen::Vector3d p = m.colPivHouseholderQr().solve(y);
    const double c = p(2), b = p(1);
    if (!(c < 0))
        return fit;
    fit.ok = true;
    fit.centreDeg = x0 - b / (2.0 * c);
    fit.peakDb = p(0) - b * b / (4.0 * c);
    fit.widthDeg = 2.0 * std::sqrt(kHalfPowerDb / -c);
    const Eigen::Index dof = m.rows() - 3;
    if (dof > 0) {
        const double s2 = (m * p - y).squaredNorm() / static_cast<double>(dof);
        const Eigen::Matrix3d cov = s2 * (m.transpose() * m).inverse();
        // width = 2 sqrt(K / -c): d width / dc = sqrt(K) (-c)^(-3/2).
        fit.widthStdDeg = std::sqrt(kHalfPowerDb) * std::pow(-c, -1.5) * std::sqrt(std::max(0.0, cov(2, 2)));
    }
    return fit;
}

namespace {

struct GridFit {
    double residual = 0, a = 0, f = 0;
};

// The best amplitudes A, F >= 0 for one lobe centre and width, and the squared residual.
GridFit fitAmplitudes(const std::vector<double> &angles, const std::vector<double> &power, double c, double w)
{
    double sgg = 0, sg = 0, s1 = 0, sgp = 0, sp = 0;
    for (std::size_t i = 0; i < angles.size(); ++i) {
        const double u = (angles[i] - c) / w;
        const double g = std::exp(-4.0 * std::log(2.0) * u * u);
        sgg += g * g, sg += g, s1 += 1, sgp += g * power[i], sp += power[i];
    }
    Eigen::Matrix2d m;
    m << sgg, sg, sg, s1;
    Eigen::Vector2d rhs(sgp, sp);
    Eigen::Vector2d x = m.fullPivLu().solve(rhs);
    if (x(1) < 0) // no negative floor: the lobe alone
        x = Eigen::Vector2d(sgg > 0 ? sgp / sgg : 0, 0);
    GridFit fit{0, x(0), x(1)};
    for (std::size_t i = 0; i < angles.size(); ++i) {
        const double u = (angles[i] - c) / w;
        const double e = fit.a * std::exp(-4.0 * std::log(2.0) * u * u) + fit.f - power[i];
        fit.residual += e * e;
    }
    return fit;
}

} // namespace

LobeOverFloorFit fitLobeOverFloor(const std::vector<double> &a, const std::vector<double> &l)
{
    LobeOverFloorFit out;
    if (a.size() < 4 || a.size() != l.size())
        return out;
    const double top = *std::max_element(l.begin(), l.end());
    std::vector<double> p;
    for (double x : l)
        p.push_back(std::pow(10.0, (x - top) / 10.0));
    const double span = a.back() - a.front();
    const double spacing = span / static_cast<double>(a.size() - 1);
    double bestC = 0, bestW = 0, best = std::numeric_limits<double>::infinity();
    auto search = [&](double c0, double c1, double dc, double w0, double w1, double dw) {
        for (double c = c0; c <= c1 + 1e-9; c += dc)
            for (double w = std::max(w0, spacing); w <= w1 + 1e-9; w += dw) {
                const GridFit g = fitAmplitudes(a, p, c, w);
                if (g.a > 0 && g.residual < best)
                    best = g.residual, bestC = c, bestW = w;
            }
    };
    // At most ~100 x 200 coarse points and 41 x 41 fine ones, whatever the scan's density.
    const double coarse = std::max(spacing, span / 100.0);
    search(a.front(), a.back(), coarse, coarse, 2.0 * span, coarse);
    search(bestC - coarse, bestC + coarse, coarse / 20.0, bestW - coarse, bestW + coarse, coarse / 20.0);
    if (!std::isfinite(best))
        return out;
    const GridFit g = fitAmplitudes(a, p, bestC, bestW);
    out.ok = true;
    out.centreDeg = bestC;
    out.lobeWidthDeg = bestW;
    out.floorDb = 10.0 * std::log10(std::max(g.f, 1e-30) / (g.a + g.f));
    // A g(h) + F = (A + F) / 2  =>  g(h) = (A - F) / (2 A).
    const double level = (g.a - g.f) / (2.0 * g.a);
    out.widthDeg = level > 0 ? bestW * std::sqrt(std::log(1.0 / level) / std::log(2.0)) : std::nan("");
    return out;
}

CrossSection analyseCrossSection(const std::vector<double> &anglesDeg, const std::vector<double> &levelsDb)
{
    CrossSection c;
    c.anglesDeg = anglesDeg;
    if (levelsDb.empty())
        return c;
    const double top = *std::max_element(levelsDb.begin(), levelsDb.end());
    c.levelsDb.reserve(levelsDb.size());
    for (double l : levelsDb)
        c.levelsDb.push_back(l - top);
    c.peakDeg = anglesDeg[peakIndex(levelsDb)];
    c.widthDeg = halfPowerWidth(anglesDeg, c.levelsDb);
    c.sidelobes = findSidelobes(anglesDeg, c.levelsDb);
    c.fit = fitGaussianLobe(anglesDeg, c.levelsDb);
    return c;
}

} // namespace radar::characterization
