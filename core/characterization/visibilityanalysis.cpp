#include "visibilityanalysis.h"

#include "lobeanalysis.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace radar::characterization {

double surfaceEchoDb(const std::vector<Frame> &frames, const SpectrumGeometry &g, double distanceM)
{
    const std::vector<double> db = meanPowerDb(frames);
    const int lo = std::max(g.firstBandBin, g.binOfRange(distanceM / 2.0));
    const int hi = std::min({g.lastBandBin, g.binOfRange(distanceM * 2.0), static_cast<int>(db.size()) - 1});
    double power = 0;
    for (int k = lo; k <= hi; ++k)
        power += std::pow(10.0, db[static_cast<std::size_t>(k)] / 10.0);
    return 10.0 * std::log10(std::max(power, 1e-30));
}

void analyseVisibilityLevels(const std::vector<double> &anglesDeg, const std::vector<double> &levelsDb,
                             VisibilityReport &report)
{
    report.angles.clear();
    report.visibilityDeg = report.rawVisibilityDeg = report.diffuseDb = std::nan("");
    if (levelsDb.empty())
        return;
    const auto best = std::max_element(levelsDb.begin(), levelsDb.end());
    const double top = *best;
    std::vector<double> relative;
    for (std::size_t i = 0; i < levelsDb.size(); ++i) {
        relative.push_back(levelsDb[i] - top);
        report.angles.push_back({anglesDeg[i], relative.back()});
    }
    report.rawVisibilityDeg = halfPowerWidth(anglesDeg, relative);
    report.centreDeg = anglesDeg[static_cast<std::size_t>(best - levelsDb.begin())];
    report.visibilityDeg = report.rawVisibilityDeg;
    const LobeOverFloorFit fit = fitLobeOverFloor(anglesDeg, relative);
    if (fit.ok && std::isfinite(fit.widthDeg)) {
        report.visibilityDeg = fit.widthDeg;
        report.centreDeg = fit.centreDeg;
    }
    if (!(report.visibilityDeg > 0))
        return;
    double power = 0;
    int n = 0;
    for (std::size_t i = 0; i < relative.size(); ++i) {
        if (std::abs(anglesDeg[i] - report.centreDeg) > report.visibilityDeg) {
            power += std::pow(10.0, relative[i] / 10.0);
            ++n;
        }
    }
    if (n > 0)
        report.diffuseDb = 10.0 * std::log10(power / n);
}

VisibilityReport analyseVisibility(const VisibilityRun &run)
{
    VisibilityReport r;
    r.material = run.params.material;
    r.distanceM = run.params.distanceM;
    const SpectrumGeometry g = geometryOf(run.context.config);
    std::map<double, double> byAngle;
    for (const VisibilityRun::Step &s : run.steps)
        byAngle[s.angleDeg] = surfaceEchoDb(s.frames, g, run.params.distanceM);
    std::vector<double> angles, levels;
    for (const auto &[a, l] : byAngle) {
        angles.push_back(a);
        levels.push_back(l);
    }
    analyseVisibilityLevels(angles, levels, r);
    return r;
}

} // namespace radar::characterization
