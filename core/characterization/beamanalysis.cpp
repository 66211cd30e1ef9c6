#include "beamanalysis.h"

#include "lobeanalysis.h"
#include "numbertext.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace radar::characterization {

bool findReflector(const std::vector<Frame> &frames, const SpectrumGeometry &g, double &rangeM, std::string &reason)
{
    const std::vector<double> db = meanPowerDb(frames);
    const int k = strongestBin(db, g.firstBandBin, g.lastBandBin);
    if (k < 0) {
        reason = "no spectrum frames arrived to find the reflector in";
        return false;
    }
    const double margin = db[static_cast<std::size_t>(k)] - bandMedianDb(db, g);
    if (margin < kTargetMarginDb) {
        reason = "no target stands out in the band (the strongest, at " + fixedText(k * g.binM, 2) + " m, is only " +
                 fixedText(margin, 1) + " dB above the median; at least " + fixedText(kTargetMarginDb, 0) +
                 " dB needed): check that the reflector is in front of the sensor";
        return false;
    }
    rangeM = k * g.binM;
    return true;
}

double gatedLevelDb(const std::vector<Frame> &frames, const SpectrumGeometry &g, double fromM, double toM)
{
    const std::vector<double> db = meanPowerDb(frames);
    const int k = strongestBin(db, g.binOfRange(fromM), g.binOfRange(toM));
    return k < 0 ? std::nan("") : db[static_cast<std::size_t>(k)];
}

namespace {

std::optional<CrossSection> section(const std::vector<BeamNode> &nodes, bool alongPan, double fixedDeg)
{
    std::map<double, double> byAngle; // sorted, one level per angle
    for (const BeamNode &n : nodes)
        if ((alongPan ? n.tiltDeg : n.panDeg) == fixedDeg)
            byAngle[alongPan ? n.panDeg : n.tiltDeg] = n.levelDb;
    std::vector<double> angles, levels;
    for (const auto &[a, l] : byAngle) {
        angles.push_back(a);
        levels.push_back(l);
    }
    return analyseCrossSection(angles, levels);
}

} // namespace

BeamReport analyseBeam(const BeamRun &run)
{
    BeamReport r;
    const SpectrumGeometry g = geometryOf(run.context.config);
    std::string reason;
    if (!findReflector(run.checkFrames, g, r.reflectorM, reason))
        return r;
    const double half = gateHalfWidthM(g);
    r.gateFromM = r.reflectorM - half;
    r.gateToM = r.reflectorM + half;
    for (const BeamRun::Node &n : run.nodes)
        r.nodes.push_back({n.panDeg, n.tiltDeg, gatedLevelDb(n.frames, g, r.gateFromM, r.gateToM)});
    if (r.nodes.empty())
        return r;
    const auto best = std::max_element(r.nodes.begin(), r.nodes.end(),
                                       [](const BeamNode &a, const BeamNode &b) { return a.levelDb < b.levelDb; });
    const double top = best->levelDb;
    const double panAtMax = best->panDeg, tiltAtMax = best->tiltDeg;
    for (BeamNode &n : r.nodes)
        n.levelDb -= top;
    // A cross-section exists when its axis was scanned (more than one value in the parameters).
    if (run.params.pan.values().size() > 1)
        r.horizontal = section(r.nodes, true, tiltAtMax);
    if (run.params.tilt.values().size() > 1)
        r.vertical = section(r.nodes, false, panAtMax);
    return r;
}

} // namespace radar::characterization
