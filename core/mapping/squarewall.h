#pragma once
// The drive's first views (the focused algorithm, docs/mapping.md, "Focused", step 4, "Before
// the views can tell"). Until a few views have seen an echo, its bearing cannot be fitted, and
// the drive's first pose looks at things no later view may ever have at its boresight (the
// part of a wall beside the start, seen only through the beam's flank). The surface the
// boresight meets square on answers from the whole strip of the beam where its range stays
// within a bin of the echo's: for a wall at distance r, out to psi with r / cos(psi) - r <= bin.
// That strip is placed on the line perpendicular to the boresight, with the line's normal.

#include "beamiterator.h"
#include "mapgrid.h"

namespace radar::mapping {

struct SquareWall {
    double rangeM = 0;        // the echo's range: the wall's distance along the boresight
    double halfSpanRad = 0;   // placed out to this offset from the boresight
    double logOdds = 0;       // evidence at the line's centre
    double sigmaRangeM = 0.0375; // footprint across the line (Gaussian)
    double sigmaAngleRad = 0.01745; // ... and beyond the span's ends
    float maxLogOdds = 3.476f;   // the clamp (logit 0.97)
};

// How far across the beam a wall square to the boresight at `rangeM` stays within `binM` of
// that range: acos(r / (r + bin)), at most `halfWidthRad`.
double squareWallHalfSpan(double rangeM, double binM, double halfWidthRad);

// Adds the evidence of `wall` to the grid's log-odds (cells clamped to maxLogOdds) and the
// line's normal (towards the sensor, weighted) to their normals; marks them seen (bit 1).
// Returns the number of cells changed. The grid needs Occupancy, Normals and Scanned, and must
// cover the span (the mapper's coverage does).
int placeSquareWall(MapGrid &grid, const BeamShape &beam, const SquareWall &wall);

} // namespace radar::mapping
