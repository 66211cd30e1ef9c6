#pragma once
// The baseline: a plain Bayes filter in log-odds, clamped as OctoMap does, with the same
// inverse sensor model (the hit / miss log-odds are ln(p(M|O)/p(M|F)) of eqs. 5.2, 5.3) and the
// same cell iteration, but no normals, no weighting and no confidence limiting.

#include "mapper.h"

namespace radar::mapping {

class LogOddsMapper : public Mapper {
public:
    explicit LogOddsMapper(const MappingParams &params);
    Algorithm algorithm() const override { return Algorithm::LogOdds; }

protected:
    void update(const ProfileInterpreter &profile, const BeamShape &beam) override;
    void fillLayers(MapSnapshot &s, unsigned layers) const override;

private:
    float m_lMin, m_lMax;
};

} // namespace radar::mapping
