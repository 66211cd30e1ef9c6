#include "mapoptions.h"

#include "numbertext.h"

#include <cmath>
#include <cstdlib>

namespace radar::mapapp {

namespace {

// The C locale's decimal point whatever the environment says (numbertext.h).
bool number(const std::string &text, double &out)
{
    return parseNumber(text, out);
}

} // namespace

std::string mapUsage()
{
    return "Usage: radar-map (--recording FILE | --scene SCENE.json) --out PREFIX [options]\n"
           "Builds an occupancy map (thesis 'Environment mapping using radar', chapter 5) and writes\n"
           "PREFIX.yaml + PREFIX.pgm (ROS map_server, trinary) and PREFIX.png (colour image).\n\n"
           "  --recording FILE     map the frames of a recording (IF or spectrum frames with poses)\n"
           "  --scene SCENE.json   simulate the scene's trajectory at the module's frame rate and map it\n"
           "  --out PREFIX         output file prefix\n"
           "  --resolution M       cell size in metres (default 0.05)\n"
           "  --algorithm NAME     focused (default: each echo placed at the bearing the views agree on),\n"
           "                       radar (the thesis' normals, confidence limiting, range weighting)\n"
           "                       or logodds (plain Bayes filter baseline)\n"
           "  --params FILE.json   mapping parameters (docs/mapping.md); --resolution overrides\n"
"  --radar-config FILE.json  radar configuration (CONFigure:ALL? keys) of the simulated drive\n"
           "  --rate HZ            scene frames per second (default: the module's frame rate)\n"
           "  --ramps ramp|whole   IF processing: per ramp, averaged (default), or the whole capture\n"
           "  --range-calibration FILE.json  the sensor's range calibration (radar-characterize range\n"
           "                       --save-calibration): echoes placed at (measured - offset) / scale\n"
           "  --evaluate           (--scene) print the map's precision and recall against the scene's walls\n"
           "  --evaluate-image FILE.png  (--scene) also draw where the map is right and wrong: occupied\n"
           "                       cells green near a true surface, red elsewhere; unmapped seeable\n"
           "                       surface points blue; the true surfaces grey (implies --evaluate)\n"
           "  --normals            draw the estimated normals of occupied cells in the PNG\n"
           "  --scale N            PNG pixels per cell edge (default 1)\n"
           "  --help, --version\n\n"
           "Prints a last line: measurements=N cells=W*H seconds=T\n"
           "Exit status: 0 success, 1 runtime failure, 2 bad usage.\n";
}

std::optional<MapOptions> parseMapOptions(const std::vector<std::string> &args, std::string &error)
{
    MapOptions o;
    std::optional<double> resolution;
    std::string paramsFile;
    auto value = [&](std::size_t &i, std::string &out) {
        if (i + 1 >= args.size()) {
            error = args[i] + " needs a value; see --help";
            return false;
        }
        out = args[++i];
        return true;
    };
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string &a = args[i];
        std::string v;
        if (a == "--help" || a == "-h") {
            o.help = true;
        } else if (a == "--version") {
            o.version = true;
        } else if (a == "--recording") {
            if (!value(i, o.recording)) return std::nullopt;
        } else if (a == "--scene") {
            if (!value(i, o.scene)) return std::nullopt;
        } else if (a == "--out") {
            if (!value(i, o.out)) return std::nullopt;
        } else if (a == "--radar-config") {
            if (!value(i, o.radarConfig)) return std::nullopt;
        } else if (a == "--params") {
            if (!value(i, paramsFile)) return std::nullopt;
        } else if (a == "--resolution") {
            double r = 0;
            if (!value(i, v)) return std::nullopt;
            if (!number(v, r) || r < 0.005 || r > 5.0) {
                error = "--resolution " + v + " is not allowed; give metres between 0.005 and 5";
                return std::nullopt;
            }
            resolution = r;
        } else if (a == "--algorithm") {
            if (!value(i, v)) return std::nullopt;
            const auto alg = mapping::parseAlgorithm(v);
            if (!alg) {
                error = "--algorithm " + v + " is unknown; allowed: focused, radar, logodds";
                return std::nullopt;
            }
            o.algorithm = *alg;
        } else if (a == "--rate") {
            if (!value(i, v)) return std::nullopt;
            if (!number(v, o.rateHz) || o.rateHz < 0.1 || o.rateHz > 10000) {
                error = "--rate " + v + " is not allowed; give frames per second between 0.1 and 10000";
                return std::nullopt;
            }
        } else if (a == "--scale") {
            double s = 0;
            if (!value(i, v)) return std::nullopt;
            if (!number(v, s) || s < 1 || s > 16 || s != std::floor(s)) {
                error = "--scale " + v + " is not allowed; give a whole number from 1 to 16";
                return std::nullopt;
            }
            o.scale = static_cast<int>(s);
        } else if (a == "--ramps") {
            if (!value(i, v)) return std::nullopt;
            if (v != "ramp" && v != "whole") {
                error = "--ramps " + v + " is unknown; allowed: ramp, whole";
                return std::nullopt;
            }
            o.perRamp = v == "ramp";
        } else if (a == "--range-calibration") {
            if (!value(i, v)) return std::nullopt;
            RangeCalibration c;
            if (!loadRangeCalibration(v, c, error)) {
                error = "--range-calibration: " + error;
                return std::nullopt;
            }
            o.rangeCalibration = c;
        } else if (a == "--evaluate") {
            o.evaluate = true;
        } else if (a == "--evaluate-image") {
            if (!value(i, o.evaluateImage)) return std::nullopt;
            o.evaluate = true;
        } else if (a == "--normals") {
            o.normals = true;
        } else {
            error = "unknown option " + a + "; see --help";
            return std::nullopt;
        }
    }
    if (o.help || o.version)
        return o;
    if (o.recording.empty() == o.scene.empty()) {
        error = "give exactly one of --recording FILE or --scene SCENE.json";
        return std::nullopt;
    }
    if (o.evaluate && o.scene.empty()) {
        error = std::string(o.evaluateImage.empty() ? "--evaluate" : "--evaluate-image")
                + " needs --scene: a recording carries no true geometry";
        return std::nullopt;
    }
    if (o.out.empty()) {
        error = "--out PREFIX is required";
        return std::nullopt;
    }
    if (!paramsFile.empty() && !mapping::loadParamsFile(paramsFile, o.params, error))
        return std::nullopt;
    if (resolution)
        o.params.resolutionM = *resolution;
    if (std::string e = mapping::validate(o.params); !e.empty()) {
        error = "mapping parameters: " + e;
        return std::nullopt;
    }
    return o;
}

} // namespace radar::mapapp
