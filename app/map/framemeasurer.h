#pragma once
// One frame into one mapping measurement, the same way for radar-map and the workbench's live
// map: IF frames through core's SpectrumPipeline (per ramp or whole capture, as asked), spectrum
// frames as they are; the pose is the frame's, the sweeper and pan angles add to its heading
// (protocol.md). Per config_id, the configuration the frames were taken with. With a range
// calibration the profile is put on the calibrated axis (core/rangecalibration.h), so that the
// map places an echo where the workbench's targets say it is.

#include "measurement.h"
#include "radarconfig.h"
#include "rangecalibration.h"
#include "spectrumpipeline.h"

#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace radar::mapapp {

class FrameMeasurer {
public:
    explicit FrameMeasurer(bool perRamp = true);

    bool perRamp() const { return m_perRamp; }
    // binM <= 0: the processor's own bin size (for spectrum frames). A later call for the same
    // id replaces it. False with `error` when the configuration is not valid.
    bool setConfiguration(std::uint32_t configId, const RadarConfig &config, double binM, std::string &error);
    void setConfiguration(std::uint32_t configId, const RadarConfig &config, double binM = 0);
    bool knows(std::uint32_t configId) const { return m_pipeline.has(configId); }
    // Profiles on the calibrated range axis from now on; nullopt = the radar's own axis.
    void setRangeCalibration(const std::optional<RangeCalibration> &calibration) { m_calibration = calibration; }
    const std::optional<RangeCalibration> &rangeCalibration() const { return m_calibration; }

    enum class Result { Ok, NoPose, UnknownConfig };
    // Fills `out` (its vectors reused) for a frame with a usable pose and a known configuration.
    Result measure(const Frame &frame, mapping::Measurement &out);
    // The same at a pose given apart from the frame's (a simulated drive's exact state).
    Result measureAt(const Frame &frame, const mapping::SensorPose &pose, mapping::Measurement &out);

private:
    bool m_perRamp;
    SpectrumPipeline m_pipeline;
    std::map<std::uint32_t, double> m_recordedBinM; // spectrum frames' bin size, where recorded
    std::optional<RangeCalibration> m_calibration;
};

} // namespace radar::mapapp
