#include "radarmapper.h"

#include "fastpow.h"
#include "updaterules.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>

namespace radar::mapping {

RadarMapper::RadarMapper(const MappingParams &params)
    : Mapper(params, MapGrid::All, 0.5f), m_bins(params.directionBins()),
      m_binRad(2.0 * std::numbers::pi / params.directionBins())
{
    for (int k = 0; k <= m_bins; ++k)
        m_pMinTable.push_back(static_cast<float>(pMinForBins(k, m_bins, params.pMinAllDirections)));
}

RadarMapper::DirectionSplit RadarMapper::splitDirections(const BeamShape &beam) const
{
    // Bins are [k, k+1) * 360/K degrees of the direction from sensor to cell. A beam narrower
    // than two bins touches at most three, told apart by which side of each boundary a cell is.
    DirectionSplit d;
    const double lo = beam.headingRad - beam.halfWidthRad, hi = beam.headingRad + beam.halfWidthRad;
    const long first = static_cast<long>(std::floor(lo / m_binRad));
    d.firstBin = static_cast<int>(((first % m_bins) + m_bins) % m_bins);
    for (long k = first + 1; k * m_binRad < hi && d.boundaries < 4; ++k) {
        d.bx[d.boundaries] = static_cast<float>(std::cos(k * m_binRad));
        d.by[d.boundaries] = static_cast<float>(std::sin(k * m_binRad));
        ++d.boundaries;
    }
    return d;
}

void RadarMapper::update(const ProfileInterpreter &profile, const BeamShape &beam)
{
    const MappingParams &P = m_params;
    RowContext x;
    x.occ = m_grid.occupancy().data();
    x.nx = m_grid.normalX().data();
    x.ny = m_grid.normalY().data();
    x.amax = m_grid.aMax().data();
    x.bits = m_grid.scanned().data();
    x.pmin = m_grid.pMin().data();
    x.pMO = profile.pMO().data();
    x.pMF = profile.pMF().data();
    x.amp = profile.amplitude().data();
    x.rw = profile.weight().data();
    x.entries = profile.entries();
    x.r0 = static_cast<float>(profile.rStart());
    x.invStep = static_cast<float>(1.0 / profile.step());
    x.split = splitDirections(beam);
    x.useNormals = P.useNormals;
    x.boundScale = P.useConfidenceLimit ? 1.0f : 0.0f;
    x.exactArc = beam.exactArc;
    // Only echoes above T are surfaces with a normal (normalsFromTargets), else any return.
    x.normalFloor = P.normalsFromTargets ? static_cast<float>(P.thresholdDb) : MapGrid::kNoReturn;
    x.invK = static_cast<float>(1.0 / beam.lineFactor());
    x.rEnd2 = static_cast<float>(beam.rEnd * beam.rEnd);
    x.ux = static_cast<float>(std::cos(beam.headingRad));
    x.uy = static_cast<float>(std::sin(beam.headingRad));
    x.res = static_cast<float>(m_grid.resolution());
    x.cosExponent = static_cast<float>(P.cosExponent);
    x.exponentTen = P.cosExponent == 10.0;
    forEachBeamRow(m_grid, beam, [&](std::size_t first, int count, float dx, float dy) {
        if (count <= 0)
            return;
        m_row.reserve(static_cast<std::size_t>(count));
        updateRow(x, first, static_cast<std::size_t>(count), dx, dy);
    });
}

void RadarMapper::Row::reserve(std::size_t n)
{
    if (n <= weight.size())
        return;
    for (auto *v : {&weight, &ux, &uy, &cs, &amp, &pMO, &pMF, &rw})
        v->resize(n);
    for (auto *v : {&entry, &bin, &in})
        v->resize(n);
}

namespace {

// Eight float lanes (AVX in the avx2 clone, two SSE registers in the default one).
using F8 = float __attribute__((vector_size(32)));
using I8 = std::int32_t __attribute__((vector_size(32)));

template <typename V, typename T> [[gnu::always_inline]] inline V load(const T *p)
{
    V v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

template <typename V, typename T> [[gnu::always_inline]] inline void store(T *p, V v) { std::memcpy(p, &v, sizeof v); }

[[gnu::always_inline]] inline F8 splat(float v) { return F8{} + v; }
[[gnu::always_inline]] inline I8 splat(std::int32_t v) { return I8{} + v; }

} // namespace

void RadarMapper::updateRow(const RowContext &x, std::size_t first, std::size_t n, float dx0, float dy)
{
    // One grid row in passes over scratch arrays; each pass is a simple loop over the row, so
    // it runs eight cells per instruction. The arithmetic is the per-cell rules'
    // (updaterules.h), in the same order; a cell outside the beam (in = 0) reads table entry 0,
    // has weight 0 and bound 0, and so keeps its value exactly (p * upd^0 = p).
    float *occ = x.occ + first, *nx = x.nx + first, *ny = x.ny + first, *amax = x.amax + first;
    float *pmin = x.pmin + first;
    std::uint16_t *bits = x.bits + first;
    Row &w = m_row;
    float *weight = w.weight.data(), *wux = w.ux.data(), *wuy = w.uy.data(), *wcs = w.cs.data();
    float *gAmp = w.amp.data(), *gMO = w.pMO.data(), *gMF = w.pMF.data(), *gRW = w.rw.data();
    std::int32_t *went = w.entry.data(), *win = w.in.data();
    const std::int32_t entries = x.entries;
    const float r0 = x.r0, invStep = x.invStep, invK = x.invK, rEnd2 = x.rEnd2, ux = x.ux, uy = x.uy;
    const bool exact = x.exactArc;
    // Range, direction, table entry and whether the cell is in the beam at all. The cell
    // centre is dx0 + k res (forEachBeamCell accumulates it instead: the same within 1e-6 m).
    const float dy2 = dy * dy, dyAlong = dy * uy, res = x.res;
#pragma GCC ivdep
    for (std::size_t k = 0; k < n; ++k) {
        const float cx = dx0 + static_cast<float>(static_cast<std::int32_t>(k)) * res;
        const float along = cx * ux + dyAlong;
        const float d2 = cx * cx + dy2;
        const float dist = std::sqrt(d2);
        const float r = exact ? dist : along * invK;
        const float inv = 1.0f / dist;
        const auto e = static_cast<std::int32_t>((r - r0) * invStep + 0.5f);
        const bool valid = (along > 0.0f) & (!exact | (d2 <= rEnd2)) & (e >= 0) & (e < entries);
        went[k] = valid ? e : 0;
        win[k] = valid ? -1 : 0;
        wux[k] = cx * inv;
        wuy[k] = dy * inv;
    }
    // The profile's table at each cell's entry: scalar loads by index (AVX2 gathers were slower).
    for (std::size_t k = 0; k < n; ++k) {
        const std::int32_t e = went[k];
        gAmp[k] = x.amp[e];
        gMO[k] = x.pMO[e];
        gMF[k] = x.pMF[e];
        gRW[k] = x.rw[e];
    }
    normalsAndDirections(x, n, amax, nx, ny);
    newDirections(n, bits, pmin);
    // Eq. 5.5: the weight, |cos phi|^k times the range term.
    if (x.exponentTen) {
#pragma GCC ivdep
        for (std::size_t k = 0; k < n; ++k) {
            const float c = wcs[k], c2 = c * c, c4 = c2 * c2;
            weight[k] = c4 * c4 * c2 * gRW[k];
        }
    } else {
        // fastPowF(0, e) is not 0: a cell that is not updated gets weight 0 explicitly.
        const float e = x.cosExponent;
#pragma GCC ivdep
        for (std::size_t k = 0; k < n; ++k) {
            const float c = wcs[k], wk = fastPowF(c, e) * gRW[k];
            weight[k] = c > 0.0f ? wk : 0.0f;
        }
    }
    // Eqs. 5.4 and 5.6 with the bound of 5.1.2 (0 where the cell is not updated: then the
    // weight is 0 too and p stays exactly as it was).
    const float boundScale = x.boundScale;
#pragma GCC ivdep
    for (std::size_t k = 0; k < n; ++k) {
        const float p = occ[k], mo = gMO[k], mf = gMF[k], bound = pmin[k];
        const float upd = mo / (mo * p + mf * (1.0f - p));
        const float q = p * fastPowF(upd, weight[k]);
        const float lo = wcs[k] > 0.0f ? bound * boundScale : 0.0f;
        occ[k] = std::min(std::max(q, lo), 1.0f);
    }
}

void RadarMapper::newDirections(std::size_t n, std::uint16_t *bits, float *pmin)
{
    // 5.1.2: a new direction bin lowers the cell's bound. Rare once an area is mapped, so eight
    // cells are tested at once and only a vector with a new bin is handled cell by cell.
    using U16x8 = std::uint16_t __attribute__((vector_size(16)));
    const float *wcs = m_row.cs.data();
    const std::int32_t *wbin = m_row.bin.data();
    auto one = [&](std::size_t k) {
        const auto mask = static_cast<std::uint16_t>(1u << wbin[k]);
        if (wcs[k] > 0.0f && !(bits[k] & mask)) {
            bits[k] |= mask;
            pmin[k] = m_pMinTable[static_cast<std::size_t>(std::popcount(bits[k]))];
        }
    };
    std::size_t k = 0;
    const I8 oneV = splat(std::int32_t{1}), zeroI = splat(std::int32_t{0});
    const F8 zero = splat(0.0f);
    for (; k + kLanes <= n; k += kLanes) {
        const I8 seen = __builtin_convertvector(load<U16x8>(bits + k), I8);
        const I8 fresh = ((seen & (oneV << load<I8>(wbin + k))) == zeroI) & (load<F8>(wcs + k) > zero);
        std::int32_t lanes[kLanes];
        store(lanes, fresh);
        bool any = false;
        for (std::size_t j = 0; j < kLanes; ++j)
            any |= lanes[j] != 0;
        if (any)
            for (std::size_t j = 0; j < kLanes; ++j)
                one(k + j);
    }
    for (; k < n; ++k)
        one(k);
}

void RadarMapper::normalsAndDirections(const RowContext &x, std::size_t n, float *amax, float *nx, float *ny)
{
    // 5.1.1: the normal points back along the strongest return seen so far; then the normal
    // term's |cos phi| (1 while a cell has no normal yet) and the scan's direction bin. Written
    // with explicit vectors: GCC does not if-convert this loop by itself.
    Row &w = m_row;
    const float *wux = w.ux.data(), *wuy = w.uy.data(), *gAmp = w.amp.data();
    float *wcs = w.cs.data();
    std::int32_t *wbin = w.bin.data();
    const std::int32_t *win = w.in.data();
    const DirectionSplit &sp = x.split;
    const float normalFloor = x.normalFloor;
    const bool useNormals = x.useNormals;
    const int nb = sp.boundaries, firstBin = sp.firstBin, bins = m_bins;
    auto one = [&](std::size_t k) {
        const bool valid = win[k] != 0;
        const float a = gAmp[k], cux = wux[k], cuy = wuy[k];
        const bool stronger = valid && a > amax[k] && a > normalFloor;
        if (stronger) {
            amax[k] = a;
            nx[k] = -cux;
            ny[k] = -cuy;
        }
        const float cs = useNormals && amax[k] != MapGrid::kNoReturn ? std::abs(nx[k] * cux + ny[k] * cuy) : 1.0f;
        wcs[k] = valid && cs > 0.0f ? cs : 0.0f;
        int bin = firstBin;
        for (int b = 0; b < nb; ++b)
            bin += sp.bx[b] * cuy - sp.by[b] * cux > 0.0f;
        wbin[k] = bin >= bins ? bin - bins : bin;
    };
    std::size_t k = 0;
    if (nb <= 2) {
        const F8 floorV = splat(normalFloor), noReturn = splat(MapGrid::kNoReturn), zero = splat(0.0f), oneV = splat(1.0f);
        const I8 useMask = splat(useNormals ? -1 : 0), absMask = splat(0x7fffffff);
        const F8 bx0 = splat(nb > 0 ? sp.bx[0] : 0.0f), by0 = splat(nb > 0 ? sp.by[0] : 0.0f);
        const F8 bx1 = splat(nb > 1 ? sp.bx[1] : 0.0f), by1 = splat(nb > 1 ? sp.by[1] : 0.0f);
        const I8 firstV = splat(firstBin), binsV = splat(bins);
        for (; k + kLanes <= n; k += kLanes) {
            const I8 valid = load<I8>(win + k);
            const F8 a = load<F8>(gAmp + k), cux = load<F8>(wux + k), cuy = load<F8>(wuy + k);
            const F8 oldA = load<F8>(amax + k), oldX = load<F8>(nx + k), oldY = load<F8>(ny + k);
            const I8 stronger = valid & (a > oldA) & (a > floorV);
            const F8 am = stronger ? a : oldA, nxk = stronger ? -cux : oldX, nyk = stronger ? -cuy : oldY;
            store(amax + k, am);
            store(nx + k, nxk);
            store(ny + k, nyk);
            const F8 dot = reinterpret_cast<F8>(reinterpret_cast<I8>(nxk * cux + nyk * cuy) & absMask);
            const F8 cs = (useMask & (am != noReturn)) ? dot : oneV;
            store(wcs + k, (valid & (cs > zero)) ? cs : zero);
            // A comparison is -1 where true: subtracting counts the boundaries crossed.
            I8 bin = firstV - (bx0 * cuy - by0 * cux > zero) - (bx1 * cuy - by1 * cux > zero);
            bin = bin >= binsV ? bin - binsV : bin;
            store(wbin + k, bin);
        }
    }
    for (; k < n; ++k)
        one(k);
}

void RadarMapper::fillLayers(MapSnapshot &s, unsigned layers) const
{
    auto same = [](float v) { return v; };
    if (layers & Occupancy)
        copyRegion(m_grid.occupancy(), s.occupancy, s, same);
    if (layers & Directions)
        copyRegion(m_grid.scanned(), s.directions, s,
                   [](std::uint16_t b) { return static_cast<std::uint8_t>(std::popcount(b)); });
    if (layers & Normals) {
        copyRegion(m_grid.normalX(), s.normalX, s, same);
        copyRegion(m_grid.normalY(), s.normalY, s, same);
        copyRegion(m_grid.aMax(), s.aMax, s, same);
    }
    if (layers & Bounds)
        copyRegion(m_grid.pMin(), s.pMin, s, same);
}

} // namespace radar::mapping
