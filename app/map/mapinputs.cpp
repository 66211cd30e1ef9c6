#include "mapinputs.h"

#include "framemeasurer.h"

#include "configjson.h"
#include "derivedparams.h"
#include "jsonparse.h"
#include "radarconfig.h"
#include "recordingreader.h"
#include "simulator.h"
#include "validation.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

namespace radar::mapapp {

namespace {

bool loadRadarConfig(const std::string &path, RadarConfig &out, std::string &error)
{
    std::ifstream in(path);
    if (!in) {
        error = path + ": cannot open the radar configuration";
        return false;
    }
    std::ostringstream text;
    text << in.rdbuf();
    nlohmann::json json; // core's parser: 1e400, deep nesting and syntax errors name the JSON path
    if (!parseJson(text.str(), json, error, {.root = "configuration"})) {
        error = path + ": " + error;
        return false;
    }
    if (json.is_object())
        json.erase("config_id");
    const auto errors = fromJson(json, RadarConfig{}, out);
    if (!errors.empty()) {
        error = path + ": " + errors.front().field + ": " + errors.front().message;
        return false;
    }
    return true;
}

} // namespace

bool mapScene(const std::string &path, const std::string &radarConfigPath, double rateHz, bool perRamp, mapping::Mapper &mapper, InputStats &stats, std::string &error,
              const RangeCalibration *calibration)
{
    sim::Scene scene;
    if (!sim::loadSceneFile(path, scene, error))
        return false; // the error names the file
    sim::Simulator simulator(scene);
    if (!simulator.hasTrajectory()) {
        error = path + ": the scene has no trajectory to drive (scene.md \"trajectory\")";
        return false;
    }
    RadarConfig config;
    if (!radarConfigPath.empty() && !loadRadarConfig(radarConfigPath, config, error))
        return false;
    config.processing.ramps = perRamp ? RampProcessing::PerRamp : RampProcessing::WholeCapture;
    const DerivedParams derived = derive(config);
    FrameMeasurer measurer(perRamp);
    if (!measurer.setConfiguration(0, config, 0, error)) {
        error = (radarConfigPath.empty() ? std::string("the default configuration") : radarConfigPath) + ": " + error;
        return false;
    }
    if (calibration)
        measurer.setRangeCalibration(*calibration);
    sim::SensorState base;
    base.x = scene.sensor.position[0];
    base.y = scene.sensor.position[1];
    base.z = scene.sensor.position[2];
    base.headingDeg = scene.sensor.headingDeg;
    const double period = rateHz > 0 ? 1.0 / rateHz : derived.framePeriodS;
    const double duration = simulator.trajectoryDuration();
    Frame frame; // kind If, config_id 0
    mapping::Measurement m;
    const auto frames = static_cast<std::uint64_t>(std::floor(duration / period + 1e-9)) + 1;
    for (std::uint64_t i = 0; i < frames; ++i) {
        const double t = i * period;
        const sim::SensorState s = simulator.trajectoryState(t, base);
        simulator.acquire(config, derived, t, s, frame.ifCodes);
        measurer.measureAt(frame, {s.x, s.y, s.z, s.headingDeg + s.sweeperDeg + s.panDeg}, m);
        ++stats.frames;
        if (!mapper.integrate(m, error)) {
            error = "simulated frame at " + std::to_string(t) + " s: " + error;
            return false;
        }
    }
    return true;
}

namespace {

// The recording's configuration `rec` as the measurer's: the settings and the recorded bin size.
bool prepareConfig(const recording::ConfigRecord &rec, FrameMeasurer &measurer, std::string &error)
{
    // Core's parser: a mutated recording may hold 1e400 or a value nested deep enough that
    // copying it would overflow the stack.
    nlohmann::json json, derivedJson;
    std::string why;
    if (!parseJson(rec.json, json, why) || (!rec.derivedJson.empty() && !parseJson(rec.derivedJson, derivedJson, why))) {
        error = "configuration " + std::to_string(rec.configId) + " is not valid JSON (" + why + ")";
        return false;
    }
    RadarConfig config;
    nlohmann::json settings = json;
    if (settings.is_object())
        settings.erase("config_id");
    const auto errors = fromJson(settings, RadarConfig{}, config);
    if (!errors.empty()) {
        error = "configuration " + std::to_string(rec.configId) + " is not usable: " + errors.front().message;
        return false;
    }
    double binM = 0;
    if (derivedJson.is_object() && derivedJson.contains("bin_m") && derivedJson["bin_m"].is_number())
        binM = derivedJson["bin_m"].get<double>();
    if (!measurer.setConfiguration(rec.configId, config, binM, why)) {
        error = "configuration " + std::to_string(rec.configId) + " is not usable: " + why;
        return false;
    }
    return true;
}

} // namespace

bool mapRecording(const std::string &path, bool perRamp, mapping::Mapper &mapper, InputStats &stats, std::string &error,
                  const RangeCalibration *calibration)
{
    recording::RecordingReader reader;
    if (!reader.open(path, error))
        return false;
    FrameMeasurer measurer(perRamp);
    if (calibration)
        measurer.setRangeCalibration(*calibration);
    recording::FrameCursor cursor = reader.cursor();
    Frame frame;
    mapping::Measurement m;
    while (cursor.next(frame, error)) {
        ++stats.frames;
        if (!frame.pose.known()) {
            ++stats.skipped;
            continue;
        }
        if (!measurer.knows(frame.configId)) {
            const recording::ConfigRecord *rec = reader.config(frame.configId);
            if (!rec) {
                error = path + ": frame " + std::to_string(frame.seq) + " names configuration "
                        + std::to_string(frame.configId) + ", which the recording does not hold";
                return false;
            }
            if (!prepareConfig(*rec, measurer, error)) {
                error = path + ": " + error;
                return false;
            }
        }
        std::string why;
        if (measurer.measure(frame, m) != FrameMeasurer::Result::Ok || !mapper.integrate(m, why))
            ++stats.skipped; // a damaged frame costs only itself
    }
    if (!error.empty()) {
        error = path + ": " + error;
        return false;
    }
    if (stats.frames == 0) {
        error = path + ": the recording holds no frames";
        return false;
    }
    if (stats.skipped == stats.frames) {
        error = path + ": none of the recording's " + std::to_string(stats.frames) + " frames has a usable pose";
        return false;
    }
    return true;
}

} // namespace radar::mapapp
