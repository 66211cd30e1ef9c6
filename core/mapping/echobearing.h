#pragma once
// Where along the beam's arc an echo came from (the focused algorithm, docs/mapping.md): a
// target at a fixed place rises and falls as the beam moves across it, by the known two-way
// beam pattern G(psi) = -3.01 (psi / h)^2 dB (half power at the half width h). Each candidate
// bearing of the echo is a world point; every recent view that had that point in its beam
// predicts the level it should have read there, and the candidate that most views agree with
// is the echo's bearing (amplitude-comparison direction finding, over the sweep, the turn and
// the drive alike). Views that had it at another range or out of the beam also tell: an echo
// of an extended wall stays consistent along the wall, an echo of a point does not.

#include "measurement.h"

#include <cstddef>
#include <span>
#include <vector>

namespace radar::mapping {

// One recent view: where the sensor was, where it looked and the raw profile it read.
struct View {
    double x = 0, y = 0;
    double ux = 1, uy = 0; // boresight unit vector
    double headingRad = 0;
    double binM = 0;
    int first = 0, last = -1; // valid bins
    std::vector<float> db;

    // The profile's level at range r (the stronger bin around it); false outside the valid bins.
    bool levelAt(double r, float &out) const;
};

// The last views that differ enough from each other (a turn or a drive adds one per step of
// heading or distance, standing still adds none): a ring of at most `capacity` views.
class ViewHistory {
public:
    ViewHistory(std::size_t capacity, double stepRad, double stepM);
    // Keeps the view if it moved or turned enough since the last kept one; returns true if kept.
    bool offer(const SensorPose &pose, std::span<const float> db, double binM, int first, int last);
    std::size_t size() const { return m_count; }
    const View &at(std::size_t i) const { return m_views[i]; } // any order
    void clear() { m_count = 0; }

private:
    std::vector<View> m_views;
    std::size_t m_next = 0, m_count = 0;
    double m_stepRad, m_stepM;
    bool m_have = false;
    double m_lastX = 0, m_lastY = 0, m_lastHeading = 0;
};

struct BearingOptions {
    double halfWidthRad = 0.2269; // h: 13 deg
    double spanRad = 0.363;       // candidates and views within +-span of the boresight (strong
                                  // echoes are detected beyond the half-power width)
    double stepRad = 0.01745;     // candidate spacing
    double residualDb = 4.0;      // a view agrees fully at 0 dB misfit, not at all beyond sqrt(2) times this
    double rangeMinM = 0.8, rangeMaxM = 25.0;
    double ambiguity = 0.3;       // candidates within this fraction of the best misfit share the echo
    double priorViews = 3;        // prior views at residualDb in each candidate's misfit
};

struct BearingFit {
    double bearingRad = 0;   // offset from the boresight, counter-clockwise positive
    double lowRad = 0, highRad = 0; // candidates about as good as the best (the ambiguity)
    double agreement = 0;    // minus the best candidate's misfit (dB^2)
    int views = 0;           // views that had the best candidate in their beam
    double spreadRad = 0;    // ... and the spread of its offsets in them (how much of the beam
                             // pattern the views sampled: what pins a point's bearing down)
    bool atEdge = false;     // the best candidate is the outermost: the source lies beyond
};

// Fits the bearing of an echo at range `r` with level `levelDb` in the view from `pose`
// (heading = boresight azimuth, degrees) against the history. `scores` is scratch.
BearingFit fitBearing(const ViewHistory &history, const SensorPose &pose, double r, double levelDb,
                      const BearingOptions &options, std::vector<double> &scores);

// The two-way beam pattern in dB at offset psi: -3.01 (psi / h)^2.
inline double beamPatternDb(double psi, double halfWidth)
{
    const double u = psi / halfWidth;
    return -3.0103 * u * u;
}

} // namespace radar::mapping
