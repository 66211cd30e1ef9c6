#pragma once
// What the map holds at one world point (the map view's cursor readout).

namespace radar::widgets {

struct MapReadout {
    bool valid = false;       // false: outside the map (or no map)
    double x = 0, y = 0;      // world metres of the point
    int cellX = 0, cellY = 0; // world cell indices
    bool observed = false;    // some measurement has scanned the cell
    float occupancy = 0.5f;   // p(O)
    bool hasPMin = false;     // the thesis algorithm keeps p_min; the log-odds baseline does not
    float pMin = 0;
    bool hasNormal = false;
    double normalDeg = 0;     // direction of the estimated normal, counter-clockwise from +x
    int scanned = 0;          // scanned direction bins
    int directionBins = 1;    // of this many
};

} // namespace radar::widgets
