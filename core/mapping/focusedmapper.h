#pragma once
// The focused algorithm (docs/mapping.md, "Focused"): puts each echo where it came from
// instead of across the whole 26 deg beam. Each target's bearing is fitted against the recent
// views (echobearing.h); its occupied evidence goes only there, scaled by its level and by how
// new the view is (a turn in place repeats one view many times); free evidence is carved up to
// the first echo, attenuated through each echo the beam passed, bounded by that attenuation,
// and weighted by the cell's normal (a miss at a grazing angle says nothing about a wall). The
// map shows as free only what a miss could have seen (near the sensor when the profile has no
// echo at all, nearer than the walls the map holds in the beam); elsewhere the misses clear
// false echoes but show at most "unknown". Cells keep log-odds, the accumulated normal, whether
// they were seen, whether such a miss saw them free and the sectors their misses came from (a
// cell's first echo keeps only the misses that could have seen it, and an echo from another face
// than its normal only those that could have seen that face: echoprior.h). Before the views
// can tell a bearing (a drive's first views), a wall square to the boresight is placed across
// its strip of the beam (squarewall.h).

#include "echobearing.h"
#include "mapper.h"
#include "shadowrays.h"

#include <initializer_list>
#include <utility>
#include <vector>

namespace radar::mapping {

class FocusedMapper : public Mapper {
public:
    explicit FocusedMapper(const MappingParams &params);
    Algorithm algorithm() const override { return Algorithm::Focused; }

    // One placed echo of the last measurement (for tests and the docs' figures).
    struct Placed {
        double rangeM = 0, bearingRad = 0, lowRad = 0, highRad = 0, weight = 0, level = 0, agreement = 0;
        int views = 0;
    };
    const std::vector<Placed> &lastPlaced() const { return m_placed; }

protected:
    void prepare(const Measurement &m) override;
    CellBox coverage(const BeamShape &beam) const override;
    void update(const ProfileInterpreter &profile, const BeamShape &beam) override;
    void fillLayers(MapSnapshot &s, unsigned layers) const override;

private:
    struct Target {
        int firstBin = 0, lastBin = 0;
        double rangeM = 0, levelDb = 0, sharpDb = 0;
    };
    void findTargets(const ProfileInterpreter &profile);
    void buildFreeTable(const ProfileInterpreter &profile, double rEnd);
    void carveFree(const BeamShape &beam);
    void mapWalls(const BeamShape &beam);
    void place(const BeamShape &beam, const Target &t, const BearingFit &fit, double weight);
    void bridgeAt(const BeamShape &beam, double rangeM, double bearingRad);
    void novelty(const SensorPose &pose); // sets m_nu and m_nuHit
    void placeStartSpan(const BeamShape &beam, const Target &t, const BearingFit &fit, double level);
    double carveEnd(const BeamShape &beam) const;
    bool shadowed(const BeamShape &beam, double rangeM, std::initializer_list<double> bearings) const;

    const Measurement *m_measurement = nullptr;
    ViewHistory m_history;
    ShadowRays m_rays; // where the map's confident walls begin along this measurement's rays
    BearingOptions m_bearing;
    std::vector<Target> m_targets;
    std::vector<std::pair<int, int>> m_zones; // bins of echoes the free carve stops at
    double m_refDb = -200;
    std::vector<Placed> m_placed;
    std::vector<double> m_scores;
    std::vector<float> m_levels;              // scratch of findTargets
    std::vector<const Target *> m_order;      // scratch of update
    std::vector<double> m_passF, m_passW;     // buildFreeTable's powers per echoes passed
    std::vector<float> m_freeW, m_freeFloor;  // per range step
    std::vector<float> m_dirWeight;           // per range band and cos^2 phi step
    int m_dirBands = 1;
    std::vector<float> m_freeFloorWall;                   // ... behind a wall the map holds
    std::vector<float> m_rayD, m_wallD;                   // first confident cell per ray of the carve
    double m_freeStep = 0;
    double m_nu = 1;    // how new this view is (the misses' weight)
    double m_nuHit = 1; // ... for the echoes' weight (a step along the boresight counts less)
    bool m_haveLast = false;
    SensorPose m_last;
    float m_lMin, m_lMax;
};

} // namespace radar::mapping
