#include "focusedmapper.h"

#include "echoprior.h"
#include "missarc.h"
#include "shadowrays.h"
#include "squarewall.h"
#include "wallbridge.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace radar::mapping {

namespace {

float logit(double p) { return static_cast<float>(std::log(p / (1.0 - p))); }

constexpr int kDirSteps = 256; // cos^2 phi table resolution
constexpr float kDirBandM = 0.5f; // ... one table per this much range
constexpr std::uint16_t kSeen = 1, kSeenFree = 2; // scanned bits: covered; carved by a miss that could see

} // namespace

FocusedMapper::FocusedMapper(const MappingParams &params)
    : Mapper(params, MapGrid::Occupancy | MapGrid::Normals | MapGrid::Scanned, 0.0f),
      m_history(static_cast<std::size_t>(params.focusHistory), params.focusHistoryStepDeg * std::numbers::pi / 180.0,
                params.focusHistoryStepM),
      m_lMin(logit(params.focusClampMin)), m_lMax(logit(params.focusClampMax))
{
    m_bearing.halfWidthRad = params.beamWidthDeg * std::numbers::pi / 360.0;
    m_bearing.spanRad = m_bearing.halfWidthRad * params.focusSpan;
    m_bearing.stepRad = params.focusCandidateStepDeg * std::numbers::pi / 180.0;
    m_bearing.residualDb = params.focusResidualDb;
    m_bearing.rangeMinM = params.rangeMinM;
    m_bearing.rangeMaxM = params.rangeMaxM;
    m_bearing.ambiguity = params.focusAmbiguity;
    // A miss weighs by the echo a surface with the cell's normal would have given at that
    // incidence: half at focusNormalDeg, the specular lobe's shape (thesis 6.2.2). A far wall's
    // echo stands less above the threshold, so less of its lobe is detected: beyond
    // focusRangeRefM the half angle shrinks as (focusRangeRefM / r)^focusNormalFalloff. One
    // table per kDirBandM of range (the carve's hottest loop looks it up per cell).
    const bool falloff = params.focusNormalFalloff > 0 && params.focusRangeRefM > 0;
    m_dirBands = falloff ? static_cast<int>(std::ceil(params.rangeMaxM / kDirBandM)) + 2 : 1;
    m_dirWeight.resize(static_cast<std::size_t>(m_dirBands) * (kDirSteps + 1));
    for (int band = 0; band < m_dirBands; ++band) {
        const double r = (band + 0.5) * kDirBandM;
        const double scale = falloff && r > params.focusRangeRefM ? std::pow(params.focusRangeRefM / r, params.focusNormalFalloff) : 1.0;
        const double half = params.focusNormalDeg * scale * std::numbers::pi / 180.0;
        for (int k = 0; k <= kDirSteps; ++k) {
            const double phi = std::acos(std::sqrt(double(k) / kDirSteps));
            m_dirWeight[static_cast<std::size_t>(band) * (kDirSteps + 1) + k] = static_cast<float>(lobeWeight(phi, half));
        }
    }
}

double FocusedMapper::carveEnd(const BeamShape &beam) const
{
    // Misses go on behind the last echo (what lies there would have answered through it).
    return m_params.focusFreeBeyondScale > 0 ? std::min(m_params.rangeMaxM, beam.rEnd + m_params.focusFreeBeyondM) : beam.rEnd;
}

void FocusedMapper::prepare(const Measurement &m) { m_measurement = &m; }

CellBox FocusedMapper::coverage(const BeamShape &beam) const
{
    // The whole circular sector (cells are iterated by their true distance), a little wider for
    // the footprint of an echo placed at the beam's edge.
    BeamShape b = beam;
    b.exactArc = true;
    b.halfWidthRad = std::min(1.4, beam.halfWidthRad * m_params.focusSpan + 3 * m_params.focusAngularSigmaDeg * std::numbers::pi / 180.0);
    b.rEnd = carveEnd(beam) + 2 * m_params.resolutionM;
    return beamBox(b, m_params.resolutionM);
}

void FocusedMapper::novelty(const SensorPose &pose)
{
    // A view repeats the last one unless the sensor moved or turned: a turn in place at the
    // module's 250 frames/s would otherwise count the same view hundreds of times.
    if (!m_haveLast) {
        m_haveLast = true;
        m_last = pose;
        m_nu = m_nuHit = 1.0;
        return;
    }
    const double dx = pose.x - m_last.x, dy = pose.y - m_last.y;
    const double moved = std::hypot(dx, dy);
    const double turned = std::abs(std::remainder(pose.headingDeg - m_last.headingDeg, 360.0));
    m_last = pose;
    m_nu = std::min(1.0, moved / m_params.focusNoveltyM + turned / m_params.focusNoveltyDeg);
    // For an echo's place, a step along the line of sight tells little that the last view did
    // not: it sees the same bearings, one range bin nearer. At a sweep's extreme, turning slowly
    // while the drive goes on along the boresight, such views pile up (the corridor's end wall
    // and box). The step across the boresight counts fully, the step along it focusNoveltyAlong,
    // if the step runs within focusNoveltyAlongDeg of the boresight's line: a view at 40-50 deg
    // to the drive (pillar-room's sweep) sees its targets move across the beam and is new.
    const double h = pose.headingDeg * std::numbers::pi / 180.0, ux = std::cos(h), uy = std::sin(h);
    const double across = std::abs(dx * uy - dy * ux), along = std::abs(dx * ux + dy * uy);
    const bool towards = along >= moved * std::cos(m_params.focusNoveltyAlongDeg * std::numbers::pi / 180.0) - 1e-12;
    const double a = towards ? m_params.focusNoveltyAlong : 1.0;
    m_nuHit = std::min(1.0, std::hypot(across, a * along) / m_params.focusNoveltyM + turned / m_params.focusNoveltyDeg);
}

void FocusedMapper::findTargets(const ProfileInterpreter &profile)
{
    // Targets as the thesis finds them (runs of sharpened bins above T); each one's range and
    // level from the parabola through its strongest raw bin and the two beside it.
    const Measurement &m = *m_measurement;
    const std::vector<float> &sharp = profile.sharpened();
    const int bins = static_cast<int>(m.db.size());
    const int first = static_cast<int>(std::ceil(m_params.rangeMinM / m.binM - 1e-9));
    const int last = std::min(bins - 1, static_cast<int>(std::floor(m_params.rangeMaxM / m.binM + 1e-9)));
    m_targets.clear();
    const float T = static_cast<float>(m_params.thresholdDb);
    // The profile's median level: what an empty bin reads (noise and clutter), the reference
    // for how strong an echo is and where the beam's first strong return lies.
    m_zones.clear();
    m_refDb = -200;
    if (last < first)
        return;
    std::vector<float> &levels = m_levels; // reused: no allocation per frame
    levels.assign(m.db.begin() + first, m.db.begin() + last + 1);
    std::nth_element(levels.begin(), levels.begin() + levels.size() / 2, levels.end());
    m_refDb = levels[levels.size() / 2];
    // Echo zones for the free carve: the targets, and any run of bins that reads strong even
    // where sharpening does not lift it above T (a wall near the band edge, a wide return).
    const double strong = m_refDb + m_params.focusStrongDb;
    for (int i = std::max(0, first); i <= last; ++i) {
        const bool hit = m.db[i] > strong || sharp[i] > T;
        if (!hit)
            continue;
        const int start = i;
        while (i + 1 <= last && (m.db[i + 1] > strong || sharp[i + 1] > T))
            ++i;
        m_zones.push_back({start, i});
        // One target per zone, at its strongest raw bin (parabola through it and its neighbours).
        int peak = start;
        for (int k = start; k <= i; ++k)
            if (m.db[k] > m.db[peak])
                peak = k;
        Target t;
        t.firstBin = start;
        t.lastBin = i;
        double offset = 0, level = m.db[peak];
        if (peak > 0 && peak + 1 < bins) {
            const double a = m.db[peak - 1], b = m.db[peak], c = m.db[peak + 1];
            const double den = a - 2 * b + c;
            if (den < 0) {
                offset = std::clamp(0.5 * (a - c) / den, -0.5, 0.5);
                level = b - 0.25 * (a - c) * offset;
            }
        }
        t.rangeM = (peak + offset) * m.binM;
        t.levelDb = level;
        float best = sharp[start];
        for (int k = start; k <= i; ++k)
            best = std::max(best, sharp[k]);
        t.sharpDb = best;
        m_targets.push_back(t);
    }
}

void FocusedMapper::buildFreeTable(const ProfileInterpreter &, double rEnd)
{
    // Free evidence by range: full in front of the first echo, less behind every echo passed
    // (walls let some power through, brick -8 dB), none within the margin around an echo, and
    // on for focusFreeBeyondM behind the last one. The floor is the two-way transmission times
    // the free bound: behind a wall nothing becomes confidently free, but a false echo placed
    // there (a corner seen through the beam's flank) is cleared by the views that saw nothing.
    const MappingParams &P = m_params;
    const double binM = m_measurement->binM;
    m_freeStep = 0.5 * P.resolutionM;
    const int count = static_cast<int>(std::ceil(rEnd / m_freeStep)) + 2;
    m_freeW.assign(static_cast<std::size_t>(count), 0.0f);
    m_freeFloor.assign(static_cast<std::size_t>(count), 0.0f);
    m_freeFloorWall.assign(static_cast<std::size_t>(count), 0.0f);
    const double pass = std::pow(10.0, P.focusPassDb / 10.0), margin = P.focusFreeMarginM;
    const int N = static_cast<int>(m_zones.size());
    // The two powers depend only on how many echoes were passed: computed once per count
    // (the same calls with the same arguments, so the same values as per entry).
    m_passF.assign(static_cast<std::size_t>(N) + 1, -1.0);
    m_passW.assign(static_cast<std::size_t>(N) + 1, 0.0);
    for (int e = 0; e < count; ++e) {
        const double d = e * m_freeStep;
        if (d < P.rangeMinM || d > rEnd)
            continue;
        int passed = 0;
        bool near = false;
        for (const auto &[b0, b1] : m_zones) {
            near |= d >= b0 * binM - margin && d <= b1 * binM + margin;
            passed += d > b1 * binM + margin;
        }
        const bool beyond = N > 0 && passed == N;
        if (near || (beyond && P.focusFreeBeyondScale <= 0))
            continue;
        // A surface behind k echoes would still have answered, through tau^k of the power: its
        // absence weighs by the one-way share (exp 1/2) and behind the last echo a little more
        // (nothing nearer can explain it), but the bound stays tau^k of the free bound.
        if (m_passF[passed] < 0) {
            m_passF[passed] = std::pow(pass, passed);
            m_passW[passed] = std::pow(m_passF[passed], P.focusFreeThroughExp);
        }
        const double f = m_passF[passed];
        const double weight = m_passW[passed] * (beyond ? P.focusFreeBeyondScale : 1.0);
        m_freeW[e] = static_cast<float>(P.focusFreeLogOdds * std::min(1.0, weight));
        m_freeFloor[e] = static_cast<float>(m_lMin * f);
        // Behind a wall the map already holds, the bound is that behind one echo even where
        // this profile missed the wall (a dashed wall's gap, a wall near the band edge).
        m_freeFloorWall[e] = passed > 0 ? m_freeFloor[e] : static_cast<float>(m_lMin * pass);
    }
}

void FocusedMapper::mapWalls(const BeamShape &b)
{
    // The distance of the first confident cell (p > focusShadowP) along rays across the carve
    // sector, one per focusFreeRayDeg, walked a cell at a time; each ray takes the nearest of
    // itself and its neighbours, so that a cell between two rays sees a wall either one met.
    m_wallD.clear();
    if (!m_params.focusFreeMapWalls || m_params.focusShadowP >= 1.0)
        return;
    const double tanH = std::tan(b.halfWidthRad), res = m_grid.resolution();
    const int rays = std::max(2, static_cast<int>(std::ceil(2 * b.halfWidthRad / (m_params.focusFreeRayDeg * std::numbers::pi / 180.0))) + 1);
    const float lim = logit(m_params.focusShadowP);
    const float *L = m_grid.occupancy().data();
    m_rayD.assign(static_cast<std::size_t>(rays), 1e30f);
    // Behind the profile's first echo the bound is that behind an echo anyway: no need to look
    // further for a wall.
    double end = b.rEnd;
    if (!m_zones.empty())
        end = std::min(end, m_zones.front().first * m_measurement->binM + m_params.focusFreeMarginM);
    for (int k = 0; k < rays; ++k) {
        const double t = -tanH + 2 * tanH * k / (rays - 1);
        const double a = b.headingRad + std::atan(t), ux = std::cos(a), uy = std::sin(a);
        for (double d = m_params.rangeMinM; d <= end; d += res) {
            const int cx = static_cast<int>(std::floor((b.sx + d * ux) / res));
            const int cy = static_cast<int>(std::floor((b.sy + d * uy) / res));
            if (!m_grid.contains(cx, cy))
                continue;
            if (L[m_grid.index(cx, cy)] > lim) {
                // Along the ray; the carve compares the cell's true distance.
                m_rayD[static_cast<std::size_t>(k)] = static_cast<float>(d);
                break;
            }
        }
    }
    m_wallD.resize(static_cast<std::size_t>(rays));
    for (int k = 0; k < rays; ++k)
        m_wallD[k] = std::min({m_rayD[k], m_rayD[std::max(0, k - 1)], m_rayD[std::min(rays - 1, k + 1)]});
}

void FocusedMapper::carveFree(const BeamShape &beam)
{
    BeamShape b = beam;
    b.exactArc = true;
    float *L = m_grid.occupancy().data();
    const float *nx = m_grid.normalX().data(), *ny = m_grid.normalY().data();
    std::uint16_t *seen = m_grid.scanned().data();
    const float ux = static_cast<float>(std::cos(b.headingRad)), uy = static_cast<float>(std::sin(b.headingRad));
    const float tanH = static_cast<float>(std::tan(b.halfWidthRad)), res = static_cast<float>(m_grid.resolution());
    const float rEnd2 = static_cast<float>(b.rEnd * b.rEnd), invStep = static_cast<float>(1.0 / m_freeStep);
    const float nu = static_cast<float>(m_nu);
    const int entries = static_cast<int>(m_freeW.size());
    mapWalls(b);
    const int rays = static_cast<int>(m_wallD.size());
    const float rayScale = rays > 1 ? static_cast<float>(rays - 1) / (2.0f * tanH) : 0.0f;
    const float wallMargin = static_cast<float>(m_params.focusFreeMarginM);
    const float nearestWall = rays > 0 ? *std::min_element(m_wallD.begin(), m_wallD.end()) - wallMargin : 1e30f;
    // A profile without any echo shows free space only near the sensor (focusMissRangeM): its
    // beam may run along a wall at a grazing angle, through it beyond a few metres.
    const float blindD = m_zones.empty() ? static_cast<float>(m_params.focusMissRangeM) : 1e30f;
    // Such a miss also has the full bound (m_freeFloor at L_min: the entries in front of the
    // first echo); found once per profile, so that the cell loop compares an index.
    const float seeFreeD = std::min(blindD, nearestWall);
    const int freeEnd = static_cast<int>(std::find_if(m_freeFloor.begin(), m_freeFloor.end(), [&](float f) { return f != m_lMin && f != 0.0f; })
                                         - m_freeFloor.begin());
    // The sector of the direction from a cell to the sensor: the boresight's opposite plus the
    // cell's offset in the beam (atan(t) ~ t within 0.3 deg at the 13 deg half width), in
    // sectors counted from a whole number of turns below, so that the conversion truncates a
    // positive number; the table wraps it to its bit.
    const bool arc = m_params.focusMissArcDeg > 0;
    const double back = (b.headingRad + std::numbers::pi) / (2 * std::numbers::pi);
    const float arcBase = static_cast<float>((back - std::floor(back)) * kMissSectors + kMissSectors);
    const float arcScale = static_cast<float>(kMissSectors / (2 * std::numbers::pi));
    // The beam (26 deg) spans at most two 30 deg sectors: the cells right of the boundary
    // t = tSplit (t = cross / along) are in the first, the others in the next; compared as
    // cross < along tSplit, without a division per cell.
    const float first = arcBase - tanH * arcScale;
    const int lowSector = static_cast<int>(first);
    const float tSplit = (static_cast<float>(lowSector + 1) - arcBase) / arcScale;
    const std::uint16_t lowBits = arc ? missSectorBit(lowSector % kMissSectors) : 0;
    const std::uint16_t highBits = arc ? missSectorBit((lowSector + 1) % kMissSectors) : 0;
    const bool flank = m_params.focusFlankMissDeg > 0 && m_params.focusFlankMissShare < 1;
    const float tanCore = static_cast<float>(std::tan(m_params.focusFlankMissDeg * std::numbers::pi / 180.0));
    forEachBeamRow(m_grid, b, [&](std::size_t first, int count, float dx0, float dy) {
        for (int k = 0; k < count; ++k) {
            const float dx = dx0 + static_cast<float>(k) * res;
            const float along = dx * ux + dy * uy, cross = ux * dy - uy * dx;
            const float d2 = dx * dx + dy * dy;
            if (along <= 0.0f || std::abs(cross) > along * tanH || d2 > rEnd2)
                continue;
            const std::size_t c = first + static_cast<std::size_t>(k);
            seen[c] |= kSeen;
            const float d = std::sqrt(d2);
            const int e = static_cast<int>(d * invStep + 0.5f);
            if (e >= entries || m_freeW[e] <= 0.0f)
                continue;
            // A cell already at its floor stays there: skip the normal's weight (most cells of
            // a well-seen room are).
            // Which ray the cell lies on only matters beyond the nearest wall and in front of
            // the profile's first echo (behind it the bound is the same).
            float floor = m_freeFloor[e];
            if (d > nearestWall && m_freeFloorWall[e] != floor) {
                const int ray = std::clamp(static_cast<int>((cross / along + tanH) * rayScale + 0.5f), 0, rays - 1);
                if (d > m_wallD[static_cast<std::size_t>(ray)] - wallMargin)
                    floor = m_freeFloorWall[e];
            }
            // A miss the map may show as free: at the full bound, within focusMissRangeM if the
            // profile has no echo at all, and nearer than every wall the map holds in the beam
            // (the rays of a wall mapped in dashes slip through its gaps, and a beam whose flank
            // crossed a wall there saw through it).
            std::uint16_t bits = e < freeEnd && d <= seeFreeD ? kSeenFree : 0;
            // Where the miss came from, for the cell's first echo (firstEchoPrior, echoprior.h); kept for
            // the cells at the floor too (a cell missed head-on after the grazing misses that
            // took it there keeps its protection).
            bits |= cross < along * tSplit ? lowBits : highBits;
            // ... and whether one came near the boresight (firstEchoPrior, echoprior.h).
            if (flank && std::abs(cross) < along * tanCore)
                bits |= kMissCoreBit;
            seen[c] |= bits;
            if (!(L[c] > floor))
                continue;
            // Only the bound: the misses still clear a false echo placed there at full weight
            // (weighing them down too cost the corridor 0.025 of precision).
            float w = m_freeW[e] * nu;
            const float n2 = nx[c] * nx[c] + ny[c] * ny[c];
            if (n2 > 0.0f) {
                // The table is indexed by cos^2 phi: no square root per cell.
                const float dot = nx[c] * dx + ny[c] * dy;
                const float cs2 = dot * dot / (d2 * n2);
                const int band = std::min(m_dirBands - 1, static_cast<int>(d * (1.0f / kDirBandM)));
                w *= m_dirWeight[static_cast<std::size_t>(band) * (kDirSteps + 1) + static_cast<std::size_t>(std::min(cs2, 1.0f) * kDirSteps)];
            }
            L[c] = std::max(L[c] - w, floor);
        }
    });
}

void FocusedMapper::placeStartSpan(const BeamShape &beam, const Target &t, const BearingFit &fit, double level)
{
    // Before the views can tell (fewer than focusMinViews had the echo, every bearing across
    // the beam as good: the drive's first views): the wall the boresight meets square on
    // answers across the strip of the beam where its range stays within a bin of the echo's.
    const MappingParams &P = m_params;
    const double h = m_bearing.halfWidthRad;
    if (!(P.focusStartSpanShare > 0) || fit.views >= P.focusMinViews || fit.lowRad > -h || fit.highRad < h)
        return;
    SquareWall s;
    s.rangeM = t.rangeM;
    s.halfSpanRad = squareWallHalfSpan(t.rangeM, m_measurement->binM, h);
    s.logOdds = P.focusHitLogOdds * m_nuHit * level * P.focusStartSpanShare;
    s.sigmaRangeM = 0.75 * P.resolutionM;
    s.sigmaAngleRad = P.focusAngularSigmaDeg * std::numbers::pi / 180.0;
    s.maxLogOdds = m_lMax;
    if (s.halfSpanRad > 0 && !shadowed(beam, t.rangeM, {-s.halfSpanRad, 0.0, s.halfSpanRad}))
        placeSquareWall(m_grid, beam, s);
}

void FocusedMapper::place(const BeamShape &beam, const Target &t, const BearingFit &fit, double weight)
{
    // The echo's footprint: its range (a few cm deep) across the bearings the views agree on,
    // falling off with a Gaussian of focusAngularSigmaDeg beyond them.
    const double sa = m_params.focusAngularSigmaDeg * std::numbers::pi / 180.0;
    const double sr = 0.75 * m_params.resolutionM;
    const double lo = fit.lowRad - 2.5 * sa, hi = fit.highRad + 2.5 * sa;
    const double r0 = std::max(0.0, t.rangeM - 2.5 * sr), r1 = t.rangeM + 2.5 * sr;
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    const int steps = std::max(2, static_cast<int>(std::ceil((hi - lo) / 0.05)));
    for (int k = 0; k <= steps; ++k) {
        const double a = beam.headingRad + lo + (hi - lo) * k / steps;
        for (double r : {r0, r1}) {
            x0 = std::min(x0, beam.sx + r * std::cos(a));
            x1 = std::max(x1, beam.sx + r * std::cos(a));
            y0 = std::min(y0, beam.sy + r * std::sin(a));
            y1 = std::max(y1, beam.sy + r * std::sin(a));
        }
    }
    const double res = m_grid.resolution();
    const CellBox box = m_grid.cellsWithin(x0, y0, x1, y1);
    float *L = m_grid.occupancy().data(), *nx = m_grid.normalX().data(), *ny = m_grid.normalY().data();
    std::uint16_t *seen = m_grid.scanned().data();
    const double hit = m_params.focusHitLogOdds * weight;
    // Cells outside the ring |d - range| < 2.51 sr weigh below exp(-0.5 * 2.51^2) < 0.05 and
    // are skipped below anyway: rejected on the squared distance before hypot and atan2 (the
    // box around a wide arc is mostly outside the ring).
    const double ringIn = std::max(0.0, t.rangeM - 2.51 * sr), ringOut = t.rangeM + 2.51 * sr;
    const double ringIn2 = ringIn * ringIn, ringOut2 = ringOut * ringOut;
    const bool clip = m_params.focusShadowClipDeg > 0 && m_params.focusShadowP < 1.0;
    for (int cy = box.y0; cy <= box.y1; ++cy)
        for (int cx = box.x0; cx <= box.x1; ++cx) {
            const double dx = (cx + 0.5) * res - beam.sx, dy = (cy + 0.5) * res - beam.sy;
            const double d2 = dx * dx + dy * dy;
            if (d2 < ringIn2 || d2 > ringOut2)
                continue;
            const double d = std::hypot(dx, dy);
            if (d <= 0)
                continue;
            const double psi = std::remainder(std::atan2(dy, dx) - beam.headingRad, 2 * std::numbers::pi);
            const double outside = psi < fit.lowRad ? fit.lowRad - psi : (psi > fit.highRad ? psi - fit.highRad : 0.0);
            const double zr = (d - t.rangeM) / sr, za = outside / sa;
            const double w = std::exp(-0.5 * (zr * zr + za * za));
            if (w < 0.05)
                continue;
            // Not behind a wall the map holds (the part of a wide footprint that the line of
            // sight reaches only through a confident cell).
            if (clip && m_rays.behind(m_grid, psi, beam.sx + dx, beam.sy + dy, d, m_params.focusShadowMarginM,
                                      m_params.focusShadowClipDepthM))
                continue;
            const std::size_t c = m_grid.index(cx, cy);
            // The free evidence this echo keeps (echoprior.h): its first echo by the
            // directions of the misses before it, a later one by the angle to its normal.
            if (L[c] < 0.0f)
                L[c] = nx[c] == 0.0f && ny[c] == 0.0f ? firstEchoPrior(L[c], seen[c], beam.headingRad + psi, m_params)
                                                      : otherFacePrior(L[c], nx[c], ny[c], -dx / d, -dy / d, m_params);
            L[c] = static_cast<float>(std::min<double>(L[c] + hit * w, m_lMax));
            nx[c] -= static_cast<float>(w * dx / d);
            ny[c] -= static_cast<float>(w * dy / d);
            seen[c] |= kSeen;
        }
}

bool FocusedMapper::shadowed(const BeamShape &beam, double rangeM, std::initializer_list<double> bearings) const
{
    // An echo behind a surface the map already holds confidently is most likely not a surface
    // (multi-path, or an edge seen through the beam's flank): walls pass -8 dB both ways.
    if (m_params.focusShadowP >= 1.0)
        return false;
    const float lim = logit(m_params.focusShadowP);
    const double res = m_grid.resolution();
    const double end = rangeM - m_params.focusShadowMarginM;
    const float *L = m_grid.occupancy().data();
    // The line of sight and the lines focusShadowWidthCells cells beside it: a wall seen at a
    // grazing angle is mapped in dashes, and a single line slips through their gaps.
    const int half = m_params.focusShadowWidthCells;
    for (double a : bearings) {
        const double ux = std::cos(beam.headingRad + a), uy = std::sin(beam.headingRad + a);
        bool blocked = false;
        for (double d = m_params.rangeMinM; d < end && !blocked; d += 0.5 * res) {
            for (int k = -half; k <= half && !blocked; ++k) {
                const int cx = static_cast<int>(std::floor((beam.sx + d * ux - k * res * uy) / res));
                const int cy = static_cast<int>(std::floor((beam.sy + d * uy + k * res * ux) / res));
                if (cx < m_grid.originX() || cy < m_grid.originY() || cx >= m_grid.originX() + m_grid.width()
                    || cy >= m_grid.originY() + m_grid.height())
                    continue;
                blocked = L[m_grid.index(cx, cy)] > lim;
            }
        }
        if (!blocked)
            return false;
    }
    return true;
}

void FocusedMapper::bridgeAt(const BeamShape &beam, double rangeM, double bearingRad)
{
    if (m_params.focusBridgeM <= 0)
        return;
    BridgeOptions o;
    o.confidentLogOdds = logit(m_params.focusShadowP < 1.0 ? m_params.focusShadowP : 0.65);
    o.freeLogOdds = logit(m_params.focusBridgeFreeP);
    o.maxGapM = m_params.focusBridgeM;
    o.normalTolDeg = m_params.focusBridgeDeg;
    const double a = beam.headingRad + bearingRad, res = m_grid.resolution();
    bridgeWall(m_grid, static_cast<int>(std::floor((beam.sx + rangeM * std::cos(a)) / res)),
               static_cast<int>(std::floor((beam.sy + rangeM * std::sin(a)) / res)), o);
}

void FocusedMapper::update(const ProfileInterpreter &profile, const BeamShape &beam)
{
    const Measurement &m = *m_measurement;
    const MappingParams &P = m_params;
    novelty(m.pose);
    findTargets(profile);
    BeamShape carve = beam;
    carve.rEnd = carveEnd(beam);
    buildFreeTable(profile, carve.rEnd);
    if (m_nu > 0)
        carveFree(carve);
    m_placed.clear();
    if (m_nu > 0) {
        // The rays of the footprint clip (place()): out to the widest footprint, its tails included.
        if (P.focusShadowClipDeg > 0 && P.focusShadowP < 1.0)
            m_rays.reset(beam.sx, beam.sy, beam.headingRad, m_bearing.spanRad + 3 * P.focusAngularSigmaDeg * std::numbers::pi / 180.0,
                         P.focusShadowClipDeg * std::numbers::pi / 180.0, P.rangeMinM, logit(P.focusShadowP),
                         P.focusShadowWidthCells);
        // The strongest targets first; weak ones beyond focusMaxTargets are left unplaced.
        std::vector<const Target *> &order = m_order;
        order.clear();
        for (const Target &t : m_targets)
            order.push_back(&t);
        std::sort(order.begin(), order.end(), [](const Target *a, const Target *b) { return a->levelDb > b->levelDb; });
        if (order.size() > static_cast<std::size_t>(P.focusMaxTargets))
            order.resize(static_cast<std::size_t>(P.focusMaxTargets));
        for (const Target *t : order) {
            const BearingFit fit = fitBearing(m_history, m.pose, t->rangeM, t->levelDb, m_bearing, m_scores);
            // Placed at its bearing only where enough views had it in their beam and they agree
            // better than the prior does (misfit below residualDb^2).
            // The views must also have seen it across a half width of the beam: a few views a
            // degree apart read the pattern's top only, where any bearing fits about as well.
            const bool agreed = !(fit.atEdge || fit.views < P.focusMinViews || fit.spreadRad < m_bearing.halfWidthRad
                                  || -fit.agreement >= P.focusResidualDb * P.focusResidualDb);
            // The echo's level above the empty bins, and its range: a bearing known to a
            // degree is 0.17 m wide at 10 m and 0.44 m at 25 m, so beyond focusRangeRefM an
            // echo's evidence falls as 1 / r (the thesis' eq. 5.5 also weighs far echoes less).
            double level = std::clamp((t->levelDb - m_refDb) / P.focusLevelSpanDb, 0.1, 1.0);
            if (P.focusRangeRefM > 0 && t->rangeM > P.focusRangeRefM)
                level *= P.focusRangeRefM / t->rangeM;
            // An extended surface answers where the boresight meets it, by its specular lobe at
            // that incidence (thesis 6.2.2), and its level peaks where the boresight is normal
            // to it, which is where the fit puts a point: so an echo whose level peaks near the
            // boresight also counts there, whether or not the views pin down a point.
            if (P.focusBoresightShare > 0 && std::abs(fit.bearingRad) <= P.focusBoresightMaxDeg * std::numbers::pi / 180.0
                && !shadowed(beam, t->rangeM, {0.0})) {
                BearingFit b = fit;
                b.bearingRad = b.lowRad = b.highRad = 0;
                place(beam, *t, b, m_nuHit * level * P.focusBoresightShare);
                bridgeAt(beam, t->rangeM, 0.0);
            }
            placeStartSpan(beam, *t, fit, level);
            if (!agreed || shadowed(beam, t->rangeM, {fit.lowRad, fit.bearingRad, fit.highRad}))
                continue;
            // An echo the views cannot pin down shares its weight over the bearings they allow:
            // a point seen from one place is spread thin, a wall seen along its length adds up.
            const double sa = P.focusAngularSigmaDeg * std::numbers::pi / 180.0;
            const double width = fit.highRad - fit.lowRad + 2 * sa;
            const double w = m_nuHit * level * std::min(1.0, P.focusSharpDeg * std::numbers::pi / 180.0 / width);
            place(beam, *t, fit, w);
            bridgeAt(beam, t->rangeM, fit.bearingRad);
            m_placed.push_back({t->rangeM, fit.bearingRad, fit.lowRad, fit.highRad, w, level, fit.agreement, fit.views});
        }
    }
    const int first = static_cast<int>(std::ceil(P.rangeMinM / m.binM - 1e-9));
    const int last = std::min(static_cast<int>(m.db.size()) - 1, static_cast<int>(std::floor(P.rangeMaxM / m.binM + 1e-9)));
    m_history.offer(m.pose, m.db, m.binM, first, last);
}

void FocusedMapper::fillLayers(MapSnapshot &s, unsigned layers) const
{
    if (layers & Occupancy) {
        copyRegion(m_grid.occupancy(), s.occupancy, s,
                   [](float l) { return static_cast<float>(1.0 / (1.0 + std::exp(-double(l)))); });
        // Shown free only where a miss could have seen a wall (kSeenFree, see carveFree); any
        // other seen cell at most as free as behind one echo ("unknown" in the PGM). The misses
        // that could not still clear false echoes in the log-odds (that is what keeps the
        // precision), they only show no free space behind walls a beam ran along or through.
        const float blind = static_cast<float>(1.0 / (1.0 + std::exp(-double(m_lMin) * std::pow(10.0, m_params.focusPassDb / 10.0))));
        const std::uint16_t *bits = m_grid.scanned().data();
        for (int row = 0; row < s.height; ++row) {
            const std::size_t from = m_grid.index(s.originX, s.originY + row);
            float *out = s.occupancy.data() + static_cast<std::size_t>(row) * s.width;
            for (int col = 0; col < s.width; ++col) {
                const std::uint16_t b = bits[from + col];
                if (b != 0 && !(b & kSeenFree))
                    out[col] = std::max(out[col], blind);
            }
        }
    }
    if (layers & Directions)
        copyRegion(m_grid.scanned(), s.directions, s, [](std::uint16_t b) { return static_cast<std::uint8_t>(b & kSeen); });
    if (layers & Normals) {
        // The accumulated normal as a unit vector (0, 0 where no echo was placed).
        copyRegion(m_grid.normalX(), s.normalX, s, [](float v) { return v; });
        copyRegion(m_grid.normalY(), s.normalY, s, [](float v) { return v; });
        for (std::size_t i = 0; i < s.normalX.size(); ++i) {
            const float n = std::hypot(s.normalX[i], s.normalY[i]);
            if (n > 0) {
                s.normalX[i] /= n;
                s.normalY[i] /= n;
            }
        }
    }
}

} // namespace radar::mapping
