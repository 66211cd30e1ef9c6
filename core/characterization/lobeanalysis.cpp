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

// The main lobe's extent: from the peak outwards while the level keeps falling.
void mainLobe(const std::vector<double> &levels, std::size_t peak, std::size_t &first, std::size_t &last)
{
    first = peak;
    while (first > 0 && levels[first - 1] <= levels[first])
        --first;
    last = peak;
    while (last + 1 < levels.size() && levels[last + 1] <= levels[last])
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
    mainLobe(l, peak, first, last);
    std::vector<std::size_t> use;
    for (std::size_t i = first; i <= last; ++i)
        if (l[i] >= l[peak] - spanDb)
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
