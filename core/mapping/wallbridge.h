#pragma once
// Wall continuity for the focused algorithm (docs/mapping.md, "Focused", step 6). A wall passed
// with a sweep is mapped where the boresight crossed it near its normal: dashes, with gaps
// where the echo was too weak or the fit put it elsewhere. A straight surface between two
// confident cells whose normals agree, and whose joining line is perpendicular to them, is
// the same surface: the cells between them that the beam covered and that nothing showed free
// are filled. A gap wider than maxGapM is left open (a doorway stays a doorway).

#include "mapgrid.h"

namespace radar::mapping {

struct BridgeOptions {
    float confidentLogOdds = 0.619f; // a cell above this (p > 0.65, the PGM's occupied) is an end
    float freeLogOdds = -1.946f;     // a gap cell below this (p < 0.125, at the free bound of
                                     // 0.12) was seen free from every side: no bridge
    double maxGapM = 1.1;            // widest gap bridged
    double normalTolDeg = 12.0;      // the ends' normals agree within this, and the line joining
                                     // them is perpendicular to their mean normal within this
};

// Bridges from the confident cell (cx, cy) along its wall, both ways, to the nearest confident
// cell within maxGapM. Returns the number of cells filled (0 when (cx, cy) is no confident cell
// with a normal, or nothing fits). Filled cells take the weaker end's log-odds and the ends'
// mean normal. The grid needs the Occupancy (log-odds), Normals and Scanned layers.
int bridgeWall(MapGrid &grid, int cx, int cy, const BridgeOptions &options);

} // namespace radar::mapping
