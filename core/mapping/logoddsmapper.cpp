#include "logoddsmapper.h"

#include <cmath>

namespace radar::mapping {

namespace {
float logit(double p) { return static_cast<float>(std::log(p / (1.0 - p))); }
} // namespace

LogOddsMapper::LogOddsMapper(const MappingParams &params)
    : Mapper(params, MapGrid::Occupancy | MapGrid::Scanned, 0.0f), m_lMin(logit(params.clampMin)),
      m_lMax(logit(params.clampMax))
{
}

void LogOddsMapper::update(const ProfileInterpreter &profile, const BeamShape &beam)
{
    float *L = m_grid.occupancy().data();
    std::uint16_t *seen = m_grid.scanned().data();
    const float *lo = profile.logOdds().data();
    const int entries = profile.entries();
    const float r0 = static_cast<float>(profile.rStart()), invStep = static_cast<float>(1.0 / profile.step());
    const float lMin = m_lMin, lMax = m_lMax;
    forEachBeamCell(m_grid, beam, [&](std::size_t c, float r, float, float) {
        const int k = static_cast<int>((r - r0) * invStep + 0.5f);
        if (k < 0 || k >= entries)
            return;
        const float l = L[c] + lo[k];
        L[c] = l < lMin ? lMin : (l > lMax ? lMax : l);
        seen[c] = 1;
    });
}

void LogOddsMapper::fillLayers(MapSnapshot &s, unsigned layers) const
{
    if (layers & Occupancy)
        copyRegion(m_grid.occupancy(), s.occupancy, s,
                   [](float l) { return static_cast<float>(1.0 / (1.0 + std::exp(-double(l)))); });
    if (layers & Directions)
        copyRegion(m_grid.scanned(), s.directions, s, [](std::uint16_t b) { return static_cast<std::uint8_t>(b); });
}

} // namespace radar::mapping
