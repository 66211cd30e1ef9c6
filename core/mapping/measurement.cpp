#include "measurement.h"

#include "numbertext.h"

#include <cmath>

namespace radar::mapping {

std::optional<Measurement> measurementFromFrame(const Frame &frame, double binM, std::string &error)
{
    if (frame.kind != FrameKind::Spectrum) {
        error = "frame " + std::to_string(frame.seq) + " is not a spectrum frame; process IF frames first";
        return std::nullopt;
    }
    if (!frame.pose.known()) {
        error = "frame " + std::to_string(frame.seq) + " has no pose (x, y and heading are needed)";
        return std::nullopt;
    }
    if (!(binM > 0) || !std::isfinite(binM)) {
        error = "bin size " + numberText(binM) + " m is not a positive number"; // C locale
        return std::nullopt;
    }
    Measurement m;
    m.pose.x = frame.pose.x;
    m.pose.y = frame.pose.y;
    m.pose.z = std::isfinite(frame.pose.z) ? frame.pose.z : 0.0;
    m.pose.headingDeg = double(frame.pose.headingDeg) + frame.sweeperDeg + frame.panDeg;
    m.db = frame.spectrumDb;
    m.binM = binM;
    return m;
}

} // namespace radar::mapping
