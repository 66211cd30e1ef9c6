#include "echobearing.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace radar::mapping {

bool View::levelAt(double r, float &out) const
{
    // The stronger of the two bins around r: an echo's peak moves by a bin with speckle and
    // with where the target falls between bins, and its level should not.
    const double f = r / binM;
    const int i = static_cast<int>(std::floor(f));
    if (i < first || i + 1 > last)
        return false;
    out = std::max(db[i], db[i + 1]);
    return true;
}

ViewHistory::ViewHistory(std::size_t capacity, double stepRad, double stepM)
    : m_views(std::max<std::size_t>(1, capacity)), m_stepRad(stepRad), m_stepM(stepM)
{
}

bool ViewHistory::offer(const SensorPose &pose, std::span<const float> db, double binM, int first, int last)
{
    const double heading = pose.headingDeg * std::numbers::pi / 180.0;
    if (m_have) {
        const double turned = std::abs(std::remainder(heading - m_lastHeading, 2 * std::numbers::pi));
        const double moved = std::hypot(pose.x - m_lastX, pose.y - m_lastY);
        if (turned < m_stepRad && moved < m_stepM)
            return false;
    }
    m_have = true;
    m_lastX = pose.x;
    m_lastY = pose.y;
    m_lastHeading = heading;
    View &v = m_views[m_next];
    v.x = pose.x;
    v.y = pose.y;
    v.headingRad = heading;
    v.ux = std::cos(heading);
    v.uy = std::sin(heading);
    v.binM = binM;
    v.first = first;
    v.last = last;
    v.db.assign(db.begin(), db.end());
    m_next = (m_next + 1) % m_views.size();
    m_count = std::min(m_count + 1, m_views.size());
    return true;
}

namespace {

// How well the views agree that the echo came from world point (px, py): each view that had
// the point in its beam read A + G(psi_j) there if it did, for one level A. The misfit is the
// spread of the views' levels with the beam pattern taken out (robust: a view misfits by at
// most 3 residualDb), with a prior of `priorViews` views at residualDb, so that a bearing seen by
// many consistent views beats one seen by few. Returns the misfit in dB^2 (lower is better).
double misfit(const ViewHistory &history, double px, double py, double levelDb, double psiNow,
              const BearingOptions &o, double tanH, int &views, double &spread)
{
    const double now = levelDb - beamPatternDb(psiNow, o.halfWidthRad);
    views = 1; // the view being placed
    double b[1024];
    b[0] = now;
    double lo = psiNow, hi = psiNow;
    const std::size_t cap = sizeof b / sizeof b[0];
    for (std::size_t j = 0; j < history.size() && static_cast<std::size_t>(views) < cap; ++j) {
        const View &v = history.at(j);
        const double dx = px - v.x, dy = py - v.y;
        const double along = dx * v.ux + dy * v.uy;
        if (along <= 0)
            continue;
        const double t = (v.ux * dy - v.uy * dx) / along; // tan of the point's offset in that view
        if (std::abs(t) > tanH)
            continue;
        const double r = std::sqrt(dx * dx + dy * dy);
        if (r < o.rangeMinM || r > o.rangeMaxM)
            continue;
        float level;
        if (!v.levelAt(r, level))
            continue;
        const double psi = std::atan(t);
        lo = std::min(lo, psi);
        hi = std::max(hi, psi);
        b[views++] = level - beamPatternDb(psi, o.halfWidthRad);
    }
    spread = hi - lo;
    // The level A the views agree on: their median (robust to the views that saw nothing).
    std::nth_element(b, b + views / 2, b + views);
    const double a = b[views / 2];
    const double clip = 9.0 * o.residualDb * o.residualDb;
    double cost = 0;
    for (int j = 0; j < views; ++j)
        cost += std::min((b[j] - a) * (b[j] - a), clip);
    return (cost + o.priorViews * o.residualDb * o.residualDb) / (views - 1 + o.priorViews);
}

} // namespace

BearingFit fitBearing(const ViewHistory &history, const SensorPose &pose, double r, double levelDb,
                      const BearingOptions &o, std::vector<double> &scores)
{
    const double heading = pose.headingDeg * std::numbers::pi / 180.0;
    const int half = std::max(0, static_cast<int>(std::floor(o.spanRad / o.stepRad + 1e-9)));
    const int n = 2 * half + 1;
    scores.assign(static_cast<std::size_t>(n), 0.0);
    // Scratch kept per thread: the fit runs up to focusMaxTargets times a frame, and two
    // allocations each were a visible share of a frame's cost.
    thread_local std::vector<int> views;
    thread_local std::vector<double> spread;
    views.assign(static_cast<std::size_t>(n), 0);
    spread.assign(static_cast<std::size_t>(n), 0.0);
    const double tanH = std::tan(o.spanRad);
    for (int k = 0; k < n; ++k) {
        const double psi = (k - half) * o.stepRad;
        const double px = pose.x + r * std::cos(heading + psi), py = pose.y + r * std::sin(heading + psi);
        scores[k] = -misfit(history, px, py, levelDb, psi, o, tanH, views[k], spread[k]);
    }
    // The best candidate only once every score is known: compared while scoring, the clockwise
    // candidates (k < half) met the boresight's score before it was computed (0, better than
    // any misfit), so an echo right of the boresight was always put on it.
    int best = half;
    for (int k = 0; k < n; ++k) {
        // Ties go to the candidate nearest the boresight, where the beam is strongest.
        if (scores[k] > scores[best] || (scores[k] == scores[best] && std::abs(k - half) < std::abs(best - half)))
            best = k;
    }
    BearingFit fit;
    // A best fit at the edge of the span says the source lies beyond it: an echo seen far off
    // the boresight (a wall's foot of the normal through the beam's flank) is not placed.
    fit.atEdge = n > 1 && (best == 0 || best == n - 1);
    fit.agreement = scores[best];
    fit.views = views[best];
    fit.spreadRad = spread[best];
    double offset = 0;
    if (best > 0 && best < n - 1) {
        // Sub-step refinement: the vertex of the parabola through the best and its neighbours.
        const double a = scores[best - 1], b = scores[best], c = scores[best + 1];
        const double den = a - 2 * b + c;
        if (den < 0)
            offset = std::clamp(0.5 * (a - c) / den, -0.5, 0.5);
    }
    fit.bearingRad = (best - half + offset) * o.stepRad;
    // The contiguous run of candidates about as good as the best: one bearing for a point, a
    // stretch of the arc for a wall the views cannot tell apart along its length.
    int lo = best, hi = best;
    const double within = scores[best] * (1.0 + o.ambiguity); // scores are negative misfits
    while (lo > 0 && scores[lo - 1] >= within)
        --lo;
    while (hi < n - 1 && scores[hi + 1] >= within)
        ++hi;
    fit.lowRad = std::min(fit.bearingRad, (lo - half) * o.stepRad);
    fit.highRad = std::max(fit.bearingRad, (hi - half) * o.stepRad);
    return fit;
}

} // namespace radar::mapping
