#pragma once
// What an echo keeps of a cell's free evidence (the focused algorithm, docs/mapping.md,
// "Focused", step 5). A miss says only that no surface there faced the sensor (a surface
// answers by its specular lobe, thesis 6.2.2); the cell's log-odds mixes misses from every
// direction, so an echo from a direction those misses could not have seen a surface facing
// must not have to fight them:
// - before the cell's first echo the misses were weighed by nothing; the cell kept the
//   sectors they came from (missarc.h), and its first echo keeps them by the angle to the
//   nearest (focusMissArcDeg), half if none came near the boresight (focusFlankMissDeg);
// - after it, misses were weighed by the cell's normal (the lobe of focusNormalDeg), so the
//   free evidence is about a surface facing that normal; an echo focusOtherFaceDeg or more
//   from it is another face (a wall seen first at a grazing angle through a weak echo, then
//   head-on) and keeps that evidence by the same lobe at the angle between the two.

#include "mappingparams.h"

#include <cmath>
#include <cstdint>
#include <numbers>

namespace radar::mapping {

// The weight of a specular lobe at `angle` from its axis, half at `halfAngle` (thesis 6.2.2):
// exp(-ln 2 (angle / halfAngle)^2), in whatever unit both are given. The misses' weight by a
// cell's normal and both priors below use it.
inline double lobeWeight(double angle, double halfAngle)
{
    const double z = angle / halfAngle;
    return std::exp(-std::numbers::ln2 * z * z);
}

// The cell's (negative) log-odds `l` as its first echo, coming from direction towardsCellRad
// (from the sensor to the cell), keeps it; `bits` is the cell's scanned layer (missarc.h).
float firstEchoPrior(float l, std::uint16_t bits, double towardsCellRad, const MappingParams &params);

// The share of the free evidence an echo keeps that comes phiDeg from the cell's normal.
double otherFaceShare(double phiDeg, const MappingParams &params);

// The cell's (negative) log-odds `l` as an echo keeps it that comes from the unit direction
// (ux, uy) (from the cell to the sensor), the cell's accumulated normal (nx, ny) not zero.
float otherFacePrior(float l, float nx, float ny, double ux, double uy, const MappingParams &params);

} // namespace radar::mapping
