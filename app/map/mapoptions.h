#pragma once
// radar-map's command line (docs/cli.md, radar-map).

#include "mapper.h"
#include "mappingparams.h"
#include "rangecalibration.h"

#include <optional>
#include <string>
#include <vector>

namespace radar::mapapp {

struct MapOptions {
    std::string recording;      // --recording FILE
    std::string scene;          // --scene SCENE.json
    std::string out;            // --out PREFIX
    mapping::Algorithm algorithm = mapping::Algorithm::Focused; // beats radar on every shipped scene (docs/mapping.md)
    mapping::MappingParams params; // --resolution and --params FILE
    std::string radarConfig;    // --radar-config: CONFigure:ALL? JSON for the simulated radar
    // --ramps: how IF frames are processed. Per ramp (default) gives the smooth range profile
    // the interpretation needs; a whole 3-ramp capture has its energy on every third bin only.
    bool perRamp = true;
    // --range-calibration FILE: the sensor's range calibration (radar-characterize range
    // --save-calibration), applied to every profile so that echoes land at their true range.
    std::optional<RangeCalibration> rangeCalibration;
    double rateHz = 0;          // --rate: scene frames per second; 0 = the module's frame rate
    bool evaluate = false;      // --evaluate: scene mode, print precision and recall
    std::string evaluateImage;  // --evaluate-image FILE.png: where the map is right and wrong
    bool normals = false;       // --normals: draw estimated normals in the PNG
    int scale = 1;              // --scale: PNG pixels per cell
    bool help = false, version = false;
};

// Parses argv. On bad usage returns nothing and `error` is one sentence saying what is wrong.
std::optional<MapOptions> parseMapOptions(const std::vector<std::string> &args, std::string &error);
std::string mapUsage();

} // namespace radar::mapapp
