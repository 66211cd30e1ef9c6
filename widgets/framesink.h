#pragma once
// Where IF (or spectrum) frames go on their way to the plots. The network client, a replay or
// a test feed frames through this interface; the widgets never see where they came from.

#include "derivedparams.h"
#include "frame.h"
#include "radarconfig.h"

#include <cstdint>
#include <vector>

namespace radar::widgets {

class FrameSink {
public:
    virtual ~FrameSink() = default;
    // The configuration frames stamped with `configId` were taken with. Given before (or at
    // the latest with) the first such frame.
    virtual void setConfiguration(const RadarConfig &config, std::uint32_t configId, const DerivedParams &derived) = 0;
    // A batch in seq order.
    virtual void pushFrames(const std::vector<Frame> &frames) = 0;
};

} // namespace radar::widgets
