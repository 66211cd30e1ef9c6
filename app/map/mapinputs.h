#pragma once
// Feeding radar-map's inputs into the mapping engine: a scene's drive through the simulator,
// or a recording's frames (IF frames through core's SpectrumPipeline, spectrum frames as they
// are), both through FrameMeasurer; with a range calibration on its calibrated axis.

#include "mapper.h"
#include "rangecalibration.h"

#include <string>

namespace radar::mapapp {

struct InputStats {
    std::uint64_t frames = 0;     // frames read or simulated
    std::uint64_t skipped = 0;    // frames without a pose or otherwise unusable
};

// rateHz 0 = the module's frame rate for the default configuration.
bool mapScene(const std::string &path, const std::string &radarConfigPath, double rateHz, bool perRamp, mapping::Mapper &mapper, InputStats &stats, std::string &error,
              const RangeCalibration *calibration = nullptr);
bool mapRecording(const std::string &path, bool perRamp, mapping::Mapper &mapper, InputStats &stats, std::string &error,
                  const RangeCalibration *calibration = nullptr);

} // namespace radar::mapapp
