#include "mapquality.h"

#include "mapwriter.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace radar::mapping {

namespace {

bool crosses(double px, double py, double qx, double qy, const Surface &s)
{
    const double rx = qx - px, ry = qy - py, ex = s.bx - s.ax, ey = s.by - s.ay;
    const double den = rx * ey - ry * ex;
    if (std::abs(den) < 1e-12)
        return false;
    const double wx = s.ax - px, wy = s.ay - py;
    const double t = (wx * ey - wy * ex) / den, u = (wx * ry - wy * rx) / den;
    return t > 1e-6 && t < 1 - 1e-6 && u >= 0 && u <= 1;
}

bool seeable(double x, double y, const Surface &s, std::size_t self, const GroundTruth &truth,
             const std::vector<SensorPose> &poses, const QualityOptions &o)
{
    const double len = s.length();
    const double nx = -(s.by - s.ay) / len, ny = (s.bx - s.ax) / len;
    const double halfBeam = o.beamWidthDeg * std::numbers::pi / 360.0;
    const double cosVis = std::cos(s.visibilityDeg * std::numbers::pi / 360.0);
    for (const SensorPose &p : poses) {
        const double dx = x - p.x, dy = y - p.y, d = std::hypot(dx, dy);
        if (d < o.rangeMinM || d > o.rangeMaxM)
            continue;
        const double off = std::remainder(std::atan2(dy, dx) - p.headingDeg * std::numbers::pi / 180.0, 2 * std::numbers::pi);
        if (std::abs(off) > halfBeam)
            continue;
        if (o.requireSpecular && std::abs(nx * dx + ny * dy) / d < cosVis)
            continue;
        bool blocked = false;
        for (std::size_t k = 0; k < truth.size() && !blocked; ++k)
            blocked = k != self && truth[k].transmittanceDb < o.opaqueDb && crosses(p.x, p.y, x, y, truth[k]);
        if (!blocked)
            return true;
    }
    return false;
}

// The drive subsampled evenly to at most maxPoses poses.
std::vector<SensorPose> evenly(const std::vector<SensorPose> &drive, int maxPoses)
{
    std::vector<SensorPose> poses;
    const std::size_t stride = std::max<std::size_t>(1, (drive.size() + maxPoses - 1) / std::max(1, maxPoses));
    for (std::size_t i = 0; i < drive.size(); i += stride)
        poses.push_back(drive[i]);
    return poses;
}

bool occupiedNear(const MapSnapshot &m, double x, double y, const QualityOptions &o)
{
    const int c0 = static_cast<int>(std::floor((x - o.toleranceM) / m.resolution)) - m.originX;
    const int c1 = static_cast<int>(std::floor((x + o.toleranceM) / m.resolution)) - m.originX;
    const int r0 = static_cast<int>(std::floor((y - o.toleranceM) / m.resolution)) - m.originY;
    const int r1 = static_cast<int>(std::floor((y + o.toleranceM) / m.resolution)) - m.originY;
    for (int r = std::max(0, r0); r <= std::min(m.height - 1, r1); ++r)
        for (int c = std::max(0, c0); c <= std::min(m.width - 1, c1); ++c)
            if (m.occupancy[m.index(c, r)] > o.occupiedThresh
                && std::hypot(m.cellCentreX(c) - x, m.cellCentreY(r) - y) <= o.toleranceM)
                return true;
    return false;
}

} // namespace

bool nearTruth(const GroundTruth &truth, const QualityOptions &o, double x, double y)
{
    for (const auto &[px, py] : o.pointTargets)
        if (std::hypot(x - px, y - py) <= o.toleranceM)
            return true;
    return distanceToTruth(truth, x, y) <= o.toleranceM;
}

MapQuality evaluateMap(const MapSnapshot &map, const GroundTruth &truth, const std::vector<SensorPose> &drive,
                       const QualityOptions &o)
{
    MapQuality q;
    for (int r = 0; r < map.height; ++r)
        for (int c = 0; c < map.width; ++c)
            if (map.occupancy[map.index(c, r)] > o.occupiedThresh) {
                ++q.occupiedCells;
                q.occupiedNearTruth += nearTruth(truth, o, map.cellCentreX(c), map.cellCentreY(r));
            }
    const std::vector<SensorPose> poses = evenly(drive, o.maxPoses);
    for (std::size_t k = 0; k < truth.size(); ++k) {
        const Surface &s = truth[k];
        const int n = std::max(1, static_cast<int>(std::ceil(s.length() / o.sampleStepM)));
        int seen = 0, recalled = 0;
        for (int i = 0; i < n; ++i) {
            const double t = (i + 0.5) / n;
            const double x = s.ax + t * (s.bx - s.ax), y = s.ay + t * (s.by - s.ay);
            if (!seeable(x, y, s, k, truth, poses, o))
                continue;
            ++seen;
            if (occupiedNear(map, x, y, o))
                ++recalled;
            else
                q.missedPoints.push_back({x, y});
        }
        q.seeableSamples += seen;
        q.recalledSamples += recalled;
        q.surfaceRecall.push_back(seen > 0 ? double(recalled) / seen : -1.0);
    }
    q.precision = q.occupiedCells > 0 ? double(q.occupiedNearTruth) / q.occupiedCells : 0.0;
    q.recall = q.seeableSamples > 0 ? double(q.recalledSamples) / q.seeableSamples : 0.0;
    return q;
}

FreeQuality evaluateFreeSpace(const MapSnapshot &map, const GroundTruth &truth, const std::vector<SensorPose> &drive,
                              const QualityOptions &o, int maxPoses)
{
    std::vector<const Surface *> opaque;
    for (const Surface &s : truth)
        if (s.transmittanceDb < o.opaqueDb)
            opaque.push_back(&s);
    const std::vector<SensorPose> poses = evenly(drive, maxPoses);
    FreeQuality q;
    for (int r = 0; r < map.height; ++r)
        for (int c = 0; c < map.width; ++c) {
            const std::size_t i = map.index(c, r);
            if (trinary(map.occupancy[i], map.observed(i)) != kPgmFree)
                continue;
            ++q.freeCells;
            const double x = map.cellCentreX(c), y = map.cellCentreY(r);
            bool visible = false;
            for (std::size_t k = 0; k < poses.size() && !visible; ++k) {
                const SensorPose &p = poses[k];
                if (std::hypot(x - p.x, y - p.y) > o.rangeMaxM)
                    continue;
                visible = std::none_of(opaque.begin(), opaque.end(), [&](const Surface *s) { return crosses(p.x, p.y, x, y, *s); });
            }
            q.freeBehindWalls += !visible;
        }
    return q;
}

} // namespace radar::mapping
