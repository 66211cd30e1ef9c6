#pragma once
// What every frame producer offers its consumer (the server's acquisition loop, the GUI's live
// view, the tools): frames in order, each when it is due, plus the configuration each frame was
// taken with. The ReplaySource implements it for recordings, so a recording can stand in for a
// live radar anywhere (lambda-radard --backend replay, radar-workbench --replay).

#include "recordingtypes.h"

#include "frame.h"

#include <cstdint>
#include <string>

namespace radar::recording {

class FrameSource {
public:
    virtual ~FrameSource() = default;
    // The next frame if it is due now; false when none is due yet, paused, or ended.
    virtual bool poll(Frame &frame) = 0;
    // Waits up to timeoutNs for the next frame to become due; false on timeout, pause or end.
    virtual bool waitFrame(Frame &frame, std::int64_t timeoutNs) = 0;
    // True once the source will produce nothing more (end without loop, or an error).
    virtual bool atEnd() const = 0;
    // Why the source ended early; empty when it did not.
    virtual std::string error() const = 0;
    // CONFigure:ALL? / DERived? JSON of a config_id this source produced; nullptr if unknown.
    virtual const ConfigRecord *config(std::uint32_t configId) const = 0;
};

} // namespace radar::recording
