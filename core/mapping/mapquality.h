#pragma once
// Map quality against a scene's true geometry: precision = share of occupied cells within a
// tolerance of a true surface; recall = share of the true surface points the drive could see
// (in range, inside the beam, in line of sight through transmissive surfaces only, and - by
// default - within the surface's specular visibility angle, so a sensor that cannot see a wall
// at grazing angles is not blamed for it) that have an occupied cell within the tolerance.

#include "groundtruth.h"
#include "mapsnapshot.h"

#include <array>
#include <vector>

namespace radar::mapping {

struct QualityOptions {
    double toleranceM = 0.3;      // about one range bin plus a cell
    double occupiedThresh = 0.65; // as the PGM's occupied_thresh
    double rangeMinM = 0.8, rangeMaxM = 25.0;
    double beamWidthDeg = 26.0;
    bool requireSpecular = true;  // a point counts as seeable only within visibility/2 of its normal
    double opaqueDb = -5.0;       // surfaces with lower transmittance block the line of sight
    double sampleStepM = 0.05;    // spacing of the surface points
    int maxPoses = 600;           // the drive is subsampled evenly to at most this many poses
    // True point scatterers (a scene's reflectors, x and y): an occupied cell within the
    // tolerance of one is a true cell, not a false one. They are not surfaces: recall counts
    // surfaces only.
    std::vector<std::array<double, 2>> pointTargets;
};

struct MapQuality {
    double precision = 0, recall = 0;
    int occupiedCells = 0, occupiedNearTruth = 0;
    int seeableSamples = 0, recalledSamples = 0;
    std::vector<double> surfaceRecall; // per surface; -1 where the drive could see none of it
    std::vector<std::array<double, 2>> missedPoints; // seeable surface points with no occupied cell near
};

// Whether an occupied cell at (x, y) counts as true: within the tolerance of a true surface or
// of one of the point targets.
bool nearTruth(const GroundTruth &truth, const QualityOptions &options, double x, double y);

MapQuality evaluateMap(const MapSnapshot &map, const GroundTruth &truth, const std::vector<SensorPose> &drive,
                       const QualityOptions &options = {});

// Free space the map shows where the drive could not have seen it (the "free" that a beam run
// along a wall it never heard from puts behind that wall): the cells the PGM shows free
// (mapwriter.h's trinary) that no pose of the drive, within rangeMaxM, sees without crossing
// an opaque true surface (transmittance below opaqueDb). Occupied-cell precision cannot see
// this error.
struct FreeQuality {
    int freeCells = 0, freeBehindWalls = 0;
    double behindShare() const { return freeCells > 0 ? double(freeBehindWalls) / freeCells : 0.0; }
};
FreeQuality evaluateFreeSpace(const MapSnapshot &map, const GroundTruth &truth, const std::vector<SensorPose> &drive,
                              const QualityOptions &options = {}, int maxPoses = 120);

} // namespace radar::mapping
