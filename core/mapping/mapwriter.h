#pragma once
// Map output: the ROS map_server pair (YAML + trinary PGM, docs/cli.md) and a colour
// PNG for people.

#include "mapsnapshot.h"
#include "pngwriter.h"

#include <string>

namespace radar::mapping {

inline constexpr double kOccupiedThresh = 0.65;
inline constexpr double kFreeThresh = 0.196;
inline constexpr std::uint8_t kPgmOccupied = 0, kPgmFree = 254, kPgmUnknown = 205;

// Trinary value of one cell: occupied above occupied_thresh, free below free_thresh, else
// (and for cells never observed) unknown.
std::uint8_t trinary(float p, bool observed);

// P5 PGM bytes, first row = north (largest y), as map_server reads it.
std::vector<std::uint8_t> encodePgm(const MapSnapshot &s);
std::string yamlText(const MapSnapshot &s, const std::string &imageFile);

// Writes PREFIX.yaml and PREFIX.pgm. On failure returns false and `error` names the file.
bool writeRosMap(const MapSnapshot &s, const std::string &prefix, std::string &error);

struct ImageOptions {
    int scale = 1;             // pixels per cell edge
    bool trajectory = true;    // draw the sensor's path
    bool normals = false;      // draw the estimated normals of occupied cells
};
// One cell's colour in the PNG (and in the workbench's live map view, which builds its lookup
// table from this so that both agree): see renderImage.
struct CellRgb {
    std::uint8_t r = 0, g = 0, b = 0;
};
CellRgb occupancyColour(float p, bool observed);

// Colours: unknown grey; free from beige (little confidence) to white (scanned from all
// directions); occupied from beige to black with p(O); trajectory blue; normals red.
RgbImage renderImage(const MapSnapshot &s, const ImageOptions &options = {});
bool writeImage(const MapSnapshot &s, const std::string &path, const ImageOptions &options, std::string &error);

} // namespace radar::mapping
