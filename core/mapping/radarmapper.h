#pragma once
// The thesis' algorithm (chapter 5): normals estimation, weighted Bayes update, range
// attenuation and confidence limiting over the six-array grid.

#include "mapper.h"

#include <array>

namespace radar::mapping {

class RadarMapper : public Mapper {
public:
    explicit RadarMapper(const MappingParams &params);
    Algorithm algorithm() const override { return Algorithm::Radar; }

protected:
    void update(const ProfileInterpreter &profile, const BeamShape &beam) override;
    void fillLayers(MapSnapshot &s, unsigned layers) const override;

private:
    // The direction bins a beam may touch: the first one and the boundaries after it.
    struct DirectionSplit {
        int firstBin = 0;
        int boundaries = 0;
        std::array<double, 4> bx{}, by{}; // unit vectors along the bin boundaries
    };
    DirectionSplit splitDirections(const BeamShape &beam) const;

    std::vector<float> m_pMinTable; // p_min by the number of scanned bins
    int m_bins;
    double m_binRad;
};

} // namespace radar::mapping
