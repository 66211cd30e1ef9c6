#pragma once
// The thesis' algorithm (chapter 5): normals estimation, weighted Bayes update, range
// attenuation and confidence limiting over the six-array grid.

#include "mapper.h"

#include <array>
#include <cstdint>
#include <vector>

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

    // Everything one measurement's update needs per grid row.
    struct RowContext {
        float *occ, *nx, *ny, *amax, *pmin;
        std::uint16_t *bits;
        const float *pMO, *pMF, *amp, *rw; // the interpreted profile's table
        int entries;
        float r0, invStep;                 // table entry of range r: (r - r0) * invStep + 1/2
        DirectionSplit split;
        bool useNormals, exactArc, exponentTen;
        float boundScale;                  // 1 with confidence limiting, 0 without
        float normalFloor, invK, rEnd2, ux, uy, res, cosExponent;
    };
    // Per-cell scratch of one row, kept between measurements.
    static constexpr std::size_t kLanes = 8;
    struct Row {
        std::vector<float> weight, ux, uy, cs, amp, pMO, pMF, rw;
        std::vector<std::int32_t> entry, bin, in; // in: -1 where the cell is in the beam, else 0
        void reserve(std::size_t n);
    };
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
    // Eight lanes where the CPU has AVX2, four (SSE2) elsewhere; chosen once at load time.
    __attribute__((target_clones("avx2", "default")))
#endif
    void updateRow(const RowContext &x, std::size_t first, std::size_t n, float dx0, float dy);
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
    __attribute__((target_clones("avx2", "default")))
#endif
    void normalsAndDirections(const RowContext &x, std::size_t n, float *amax, float *nx, float *ny);
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
    __attribute__((target_clones("avx2", "default")))
#endif
    void newDirections(std::size_t n, std::uint16_t *bits, float *pmin);

    Row m_row;
    std::vector<float> m_pMinTable; // p_min by the number of scanned bins
    int m_bins;
    double m_binRad;
};

} // namespace radar::mapping
