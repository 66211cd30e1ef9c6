#pragma once
// The map view's layers, each switchable on its own, and the robot state the host feeds it.

#include <QFlags>

namespace radar::widgets {

enum class MapLayer : unsigned {
    Occupancy = 1,   // p(O): free shaded by confidence, as radar-map's PNG
    PMin = 2,        // the confidence bound p_min (thesis algorithm only)
    Normals = 4,     // estimated normals of occupied cells, as short arrows when zoomed in
    Scanned = 8,     // number of scanned direction bins per cell
    Trajectory = 16, // the sensor's path
    Robot = 32,      // the robot and its current sensor cone
    Targets = 64,    // the last frame's targets as dots
    Grid = 128,      // metric grid lines
};
Q_DECLARE_FLAGS(MapLayers, MapLayer)
Q_DECLARE_OPERATORS_FOR_FLAGS(MapLayers)

inline constexpr MapLayer kAllMapLayers[] = {MapLayer::Occupancy, MapLayer::PMin,  MapLayer::Normals,
                                             MapLayer::Scanned,   MapLayer::Trajectory, MapLayer::Robot,
                                             MapLayer::Targets,   MapLayer::Grid};

// Where the robot is and where its sensor looks, in world metres and degrees (azimuth
// counter-clockwise from +x, as the mapping engine's poses).
struct MapRobot {
    bool valid = false;         // false: nothing drawn (no usable pose yet)
    double x = 0, y = 0;
    double headingDeg = 0;      // the robot's (mount's) heading
    double beamHeadingDeg = 0;  // the boresight: mount heading + sweeper + pan
    double beamWidthDeg = 26;   // the cone's full opening
    double rangeM = 25;         // the cone's length (the map's range limit)
};

} // namespace radar::widgets
