#include "radarmapper.h"

#include "fastpow.h"
#include "updaterules.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>

namespace radar::mapping {

RadarMapper::RadarMapper(const MappingParams &params)
    : Mapper(params, MapGrid::All, 0.5f), m_bins(params.directionBins()),
      m_binRad(2.0 * std::numbers::pi / params.directionBins())
{
    constexpr std::size_t kBatch = 1024;
    for (auto *v : {&m_batch.p, &m_batch.pMO, &m_batch.pMF, &m_batch.w, &m_batch.range, &m_batch.pMin})
        v->resize(kBatch);
    m_batch.index.resize(kBatch);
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
    float *occ = m_grid.occupancy().data();
    float *nx = m_grid.normalX().data();
    float *ny = m_grid.normalY().data();
    float *amax = m_grid.aMax().data();
    std::uint16_t *bits = m_grid.scanned().data();
    float *pmin = m_grid.pMin().data();
    const float *pMO = profile.pMO().data();
    const float *pMF = profile.pMF().data();
    const float *amp = profile.amplitude().data();
    const float *rw = profile.weight().data();
    const int entries = profile.entries();
    const float r0 = static_cast<float>(profile.rStart()), invStep = static_cast<float>(1.0 / profile.step());
    const DirectionSplit split = splitDirections(beam);
    const bool useNormals = P.useNormals, limit = P.useConfidenceLimit;
    // Only echoes above T are surfaces with a normal (normalsFromTargets), else any return.
    const float normalFloor = P.normalsFromTargets ? static_cast<float>(P.thresholdDb) : MapGrid::kNoReturn;

    const int bins = m_bins;
    const float *pMinTable = m_pMinTable.data();
    Batch &batch = m_batch;
    std::uint32_t *bIndex = batch.index.data();
    float *bP = batch.p.data(), *bMO = batch.pMO.data(), *bMF = batch.pMF.data(), *bW = batch.w.data();
    float *bRange = batch.range.data(), *bMin = batch.pMin.data();
    const std::size_t capacity = batch.index.size();
    std::size_t n = 0;
    auto drain = [&] {
        batch.size = n;
        flush(occ);
        n = 0;
    };

    forEachBeamCell(m_grid, beam, [&](std::size_t c, float r, float dx, float dy) {
        const int k = static_cast<int>((r - r0) * invStep + 0.5f);
        if (k < 0 || k >= entries)
            return;
        // 5.1.1: the normal points back along the strongest return seen so far.
        if (amp[k] > amax[c] && amp[k] > normalFloor) {
            amax[c] = amp[k];
            nx[c] = -dx;
            ny[c] = -dy;
        }
        // The normal term's cosine (1 while a cell has no normal yet); the power and the range
        // term are applied in flush().
        const float cs = useNormals && amax[c] != MapGrid::kNoReturn ? std::abs(nx[c] * dx + ny[c] * dy) : 1.0f;
        if (!(cs > 0.0f))
            return; // zero weight: no effect at all (5.1.1)
        // 5.1.2: which direction bin this scan comes from.
        int bin = split.firstBin;
        for (int b = 0; b < split.boundaries; ++b)
            bin += split.bx[b] * dy - split.by[b] * dx > 0.0f;
        bin = bin >= bins ? bin - bins : bin;
        const std::uint16_t mask = static_cast<std::uint16_t>(1u << bin);
        if (!(bits[c] & mask)) {
            bits[c] |= mask;
            pmin[c] = pMinTable[std::popcount(bits[c])];
        }
        // Eqs. 5.4 and 5.6, computed in flush().
        bIndex[n] = static_cast<std::uint32_t>(c);
        bP[n] = occ[c];
        bMO[n] = pMO[k];
        bMF[n] = pMF[k];
        bW[n] = cs;
        bRange[n] = rw[k];
        bMin[n] = limit ? pmin[c] : 0.0f;
        if (++n == capacity)
            drain();
    }, drain);
}

void RadarMapper::flush(float *occupancy)
{
    Batch &b = m_batch;
    const std::size_t n = b.size;
    float *p = b.p.data();
    const float *mo = b.pMO.data(), *mf = b.pMF.data(), *lo = b.pMin.data(), *rw = b.range.data();
    float *w = b.w.data();
    // Eq. 5.5: w = |cos phi|^k times the range term (w holds |cos phi| until here).
    if (m_params.cosExponent == 10.0) {
        for (std::size_t i = 0; i < n; ++i) {
            const float c2 = w[i] * w[i], c4 = c2 * c2;
            w[i] = c4 * c4 * c2 * rw[i];
        }
    } else {
        const float k = static_cast<float>(m_params.cosExponent);
        for (std::size_t i = 0; i < n; ++i)
            w[i] = fastPowF(w[i], k) * rw[i];
    }
    for (std::size_t i = 0; i < n; ++i) {
        const float upd = mo[i] / (mo[i] * p[i] + mf[i] * (1.0f - p[i]));
        float q = p[i] * fastPowF(upd, w[i]);
        p[i] = std::min(std::max(q, lo[i]), 1.0f);
    }
    for (std::size_t i = 0; i < n; ++i)
        occupancy[b.index[i]] = p[i];
    b.size = 0;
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
