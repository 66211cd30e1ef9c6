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
        std::array<float, 4> bx{}, by{}; // unit vectors along the bin boundaries
    };
    DirectionSplit splitDirections(const BeamShape &beam) const;

    // The Bayes update of eq. 5.6 is batched per grid row: gathered first, then computed in
    // one dependency-free loop the compiler vectorises, then scattered back.
    struct Batch {
        std::vector<std::uint32_t> index;
        std::vector<float> p, pMO, pMF, w, range, pMin;
        std::size_t size = 0;
    };
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
    // Eight lanes where the CPU has AVX2, four (SSE2) elsewhere; chosen once at load time.
    __attribute__((target_clones("avx2", "default")))
#endif
    void flush(float *occupancy);

    Batch m_batch;
    std::vector<float> m_pMinTable; // p_min by the number of scanned bins
    int m_bins;
    double m_binRad;
};

} // namespace radar::mapping
