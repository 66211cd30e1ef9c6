// radar-map: builds an occupancy map from a recording or a simulated scene drive and writes
// the ROS map_server pair plus a colour PNG (docs/cli.md).

#include "mapinputs.h"
#include "mapoptions.h"
#include "mapquality.h"
#include "qualityimage.h"
#include "jsonparse.h"
#include "mapwriter.h"
#include "scene.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "radar/version.h"

#include <chrono>
#include <cstdio>
#include <exception>
#include <iostream>

using namespace radar;

namespace {

bool evaluate(const mapapp::MapOptions &o, const mapping::MappingParams &params, const mapping::MapSnapshot &snapshot)
{
    std::ifstream in(o.scene, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    mapping::GroundTruth truth;
    std::string error;
    nlohmann::json scene; // core's parser: never throws, refuses deep nesting, names the path
    if (!parseJson(text.str(), scene, error, {.root = "scene"})) {
        std::cerr << "radar-map: " << o.scene << ": " << error << "\n";
        return false;
    }
    if (!mapping::groundTruthFromScene(scene, truth, error)) {
        std::cerr << "radar-map: " << o.scene << ": " << error << "\n";
        return false;
    }
    mapping::QualityOptions q;
    if (!mapping::reflectorsFromScene(scene, q.pointTargets, error)) {
        std::cerr << "radar-map: " << o.scene << ": " << error << "\n";
        return false;
    }
    q.rangeMinM = params.rangeMinM;
    q.rangeMaxM = params.rangeMaxM;
    q.beamWidthDeg = params.beamWidthDeg;
    const mapping::MapQuality r = mapping::evaluateMap(snapshot, truth, snapshot.trajectory, q);
    const mapping::FreeQuality f = mapping::evaluateFreeSpace(snapshot, truth, snapshot.trajectory, q);
    std::printf("precision=%.3f recall=%.3f occupied=%d seeable=%d tolerance=%.2f free=%d free_behind_walls=%.3f\n",
                r.precision, r.recall, r.occupiedCells, r.seeableSamples, q.toleranceM, f.freeCells, f.behindShare());
    if (!o.evaluateImage.empty()
        && !mapping::writePng(mapping::qualityImage(snapshot, truth, r, q, o.scale), o.evaluateImage, error)) {
        std::cerr << "radar-map: " << error << "\n";
        return false;
    }
    return true;
}

// The output folder must exist before the (possibly long) mapping starts.
bool outputWritable(const std::string &prefix)
{
    const std::filesystem::path dir = std::filesystem::path(prefix).parent_path();
    std::error_code ec;
    if (!dir.empty() && !std::filesystem::is_directory(dir, ec)) {
        std::cerr << "radar-map: the output folder " << dir.string() << " does not exist\n";
        return false;
    }
    return true;
}

int run(const mapapp::MapOptions &o)
{
    const auto start = std::chrono::steady_clock::now();
    if (!outputWritable(o.out))
        return 1;
    mapping::MappingParams params = o.params;
    // The beam width comes from the sensor model: a scene's own azimuth_hpbw_deg replaces the
    // default unless the parameters set another one.
    sim::Scene scene;
    std::string ignored;
    if (!o.scene.empty() && params.beamWidthDeg == mapping::MappingParams{}.beamWidthDeg
        && sim::loadSceneFile(o.scene, scene, ignored))
        params.beamWidthDeg = scene.sensor.azimuthHpbwDeg;
    auto mapper = mapping::makeMapper(o.algorithm, params);
    mapapp::InputStats stats;
    std::string error;
    const RangeCalibration *calibration = o.rangeCalibration ? &*o.rangeCalibration : nullptr;
    const bool ok = o.scene.empty()
                        ? mapapp::mapRecording(o.recording, o.perRamp, *mapper, stats, error, calibration)
                        : mapapp::mapScene(o.scene, o.radarConfig, o.rateHz, o.perRamp, *mapper, stats, error, calibration);
    if (!ok) {
        std::cerr << "radar-map: " << error << "\n";
        return 1;
    }
    if (stats.skipped > 0)
        std::cerr << "radar-map: skipped " << stats.skipped << " of " << stats.frames << " frames without a usable pose\n";
    // Only the layers the writers use: a big map's full snapshot would double the memory.
    const mapping::MapSnapshot snapshot = mapper->snapshot(mapping::Mapper::Occupancy | mapping::Mapper::Directions
                                                           | mapping::Mapper::Trajectory
                                                           | (o.normals ? mapping::Mapper::Normals : 0u));
    mapping::ImageOptions image;
    image.normals = o.normals;
    image.scale = o.scale;
    if (!mapping::writeRosMap(snapshot, o.out, error) || !mapping::writeImage(snapshot, o.out + ".png", image, error)) {
        std::cerr << "radar-map: " << error << "\n";
        return 1;
    }
    if (o.evaluate && !evaluate(o, params, snapshot))
        return 1;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("measurements=%llu cells=%d*%d seconds=%.2f\n", static_cast<unsigned long long>(snapshot.measurements),
                snapshot.width, snapshot.height, seconds);
    return 0;
}

} // namespace

int main(int argc, char **argv)
{
    try {
        std::string error;
        const auto options = mapapp::parseMapOptions(std::vector<std::string>(argv + 1, argv + argc), error);
        if (!options) {
            std::cerr << "radar-map: " << error << "\n";
            return 2;
        }
        if (options->help) {
            std::cout << mapapp::mapUsage();
            return 0;
        }
        if (options->version) {
            std::cout << "radar-map " << kVersion << "\n";
            return 0;
        }
        return run(*options);
    } catch (const std::bad_alloc &) {
        std::cerr << "radar-map: out of memory while mapping; try a coarser --resolution\n";
        return 1;
    } catch (const std::exception &e) {
        std::cerr << "radar-map: " << e.what() << "\n";
        return 1;
    }
}
