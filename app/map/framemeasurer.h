#pragma once
// One frame into one mapping measurement, the same way for radar-map and the workbench's live
// map: IF frames through core's IfProcessor (per ramp or whole capture, as asked), spectrum
// frames as they are; the pose is the frame's, the sweeper and pan angles add to its heading
// (protocol.md). Per config_id, the configuration the frames were taken with.

#include "measurement.h"
#include "radarconfig.h"

#include <cstdint>
#include <map>
#include <memory>

namespace radar {
class IfProcessor;
}

namespace radar::mapapp {

class FrameMeasurer {
public:
    explicit FrameMeasurer(bool perRamp = true);
    ~FrameMeasurer();
    FrameMeasurer(FrameMeasurer &&) noexcept;
    FrameMeasurer &operator=(FrameMeasurer &&) noexcept;

    bool perRamp() const { return m_perRamp; }
    // binM <= 0: the processor's own bin size. A later call for the same id replaces it.
    void setConfiguration(std::uint32_t configId, const RadarConfig &config, double binM = 0);
    bool knows(std::uint32_t configId) const { return m_configs.count(configId) > 0; }

    enum class Result { Ok, NoPose, UnknownConfig };
    // Fills `out` (its vectors reused) for a frame with a usable pose and a known configuration.
    Result measure(const Frame &frame, mapping::Measurement &out);

private:
    struct Config {
        std::unique_ptr<IfProcessor> processor;
        double binM = 0;
    };
    bool m_perRamp;
    std::map<std::uint32_t, Config> m_configs;
};

} // namespace radar::mapapp
