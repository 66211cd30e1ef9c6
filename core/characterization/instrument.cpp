#include "instrument.h"

namespace radar::characterization {

bool InstrumentInfo::has(Device d) const
{
    switch (d) {
    case Device::PanTilt: return hasPanTilt;
    case Device::Stage: return hasStage;
    case Device::SimSample:
    case Device::SimSensor: return isSimulator;
    }
    return false;
}

const char *toString(Request::Kind kind)
{
    switch (kind) {
    case Request::Kind::Probe: return "probe";
    case Request::Kind::Collect: return "collect";
    case Request::Kind::MovePanTilt: return "move pan-tilt";
    case Request::Kind::MoveStage: return "move stage";
    case Request::Kind::PlaceSensor: return "place sensor";
    case Request::Kind::SetSample: return "set sample";
    case Request::Kind::HandStep: return "hand step";
    }
    return "request";
}

} // namespace radar::characterization
