#include "radarmapper.h"

#include "fastmath.h"
#include "updaterules.h"

#include <bit>
#include <cmath>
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
        d.bx[d.boundaries] = std::cos(k * m_binRad);
        d.by[d.boundaries] = std::sin(k * m_binRad);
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
    const double r0 = profile.rStart(), invStep = 1.0 / profile.step();
    const DirectionSplit split = splitDirections(beam);
    const bool tenth = P.cosExponent == 10.0;
    const bool useNormals = P.useNormals, limit = P.useConfidenceLimit;
    const double exponent = P.cosExponent;

    forEachBeamCell(m_grid, beam, [&](std::size_t c, double r, double dx, double dy) {
        const int k = static_cast<int>((r - r0) * invStep + 0.5);
        if (k < 0 || k >= entries)
            return;
        // 5.1.1: the normal points back along the strongest return seen so far.
        if (amp[k] > amax[c]) {
            amax[c] = amp[k];
            nx[c] = static_cast<float>(-dx);
            ny[c] = static_cast<float>(-dy);
        }
        double w = rw[k];
        if (useNormals) {
            const double cs = std::abs(nx[c] * dx + ny[c] * dy);
            if (tenth) {
                const double c2 = cs * cs, c4 = c2 * c2;
                w *= c4 * c4 * c2;
            } else {
                w *= cs > 0 ? fastPow(cs, exponent) : 0.0;
            }
        }
        if (!(w > 0))
            return; // zero weight: no effect at all (5.1.1)
        // 5.1.2: which direction bin this scan comes from.
        int bin = split.firstBin;
        for (int b = 0; b < split.boundaries; ++b)
            bin += split.bx[b] * dy - split.by[b] * dx > 0;
        if (bin >= m_bins)
            bin -= m_bins;
        const std::uint16_t mask = static_cast<std::uint16_t>(1u << bin);
        if (!(bits[c] & mask)) {
            bits[c] |= mask;
            pmin[c] = m_pMinTable[std::popcount(bits[c])];
        }
        // Eqs. 5.4 and 5.6.
        double p = occ[c];
        const double upd = pMO[k] / (pMO[k] * p + pMF[k] * (1.0 - p));
        p *= w == 1.0 ? upd : fastPow(upd, w);
        if (limit && p < pmin[c])
            p = pmin[c];
        occ[c] = static_cast<float>(p > 1.0 ? 1.0 : p);
    });
}

void RadarMapper::fillLayers(MapSnapshot &s, unsigned layers) const
{
    if (layers & Occupancy)
        s.occupancy = m_grid.occupancy();
    if (layers & Directions) {
        s.directions.resize(m_grid.cellCount());
        const auto &bits = m_grid.scanned();
        for (std::size_t i = 0; i < bits.size(); ++i)
            s.directions[i] = static_cast<std::uint8_t>(std::popcount(bits[i]));
    }
    if (layers & Normals) {
        s.normalX = m_grid.normalX();
        s.normalY = m_grid.normalY();
        s.aMax = m_grid.aMax();
    }
    if (layers & Bounds)
        s.pMin = m_grid.pMin();
}

} // namespace radar::mapping
