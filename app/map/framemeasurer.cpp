#include "framemeasurer.h"

#include "ifprocessor.h"

#include <cmath>

namespace radar::mapapp {

FrameMeasurer::FrameMeasurer(bool perRamp) : m_perRamp(perRamp) {}
FrameMeasurer::~FrameMeasurer() = default;
FrameMeasurer::FrameMeasurer(FrameMeasurer &&) noexcept = default;
FrameMeasurer &FrameMeasurer::operator=(FrameMeasurer &&) noexcept = default;

void FrameMeasurer::setConfiguration(std::uint32_t configId, const RadarConfig &config, double binM)
{
    RadarConfig c = config;
    c.processing.ramps = m_perRamp ? RampProcessing::PerRamp : RampProcessing::WholeCapture;
    Config entry;
    entry.processor = std::make_unique<IfProcessor>(c);
    entry.binM = binM > 0 ? binM : entry.processor->derived().binM;
    m_configs[configId] = std::move(entry);
}

FrameMeasurer::Result FrameMeasurer::measure(const Frame &frame, mapping::Measurement &out)
{
    if (!frame.pose.known())
        return Result::NoPose;
    auto it = m_configs.find(frame.configId);
    if (it == m_configs.end())
        return Result::UnknownConfig;
    if (frame.kind == FrameKind::If) {
        const Spectrum &s = it->second.processor->process(frame.ifCodes);
        out.db = s.db;
        out.binM = s.binM;
    } else {
        out.db = frame.spectrumDb;
        out.binM = it->second.binM;
    }
    out.pose = {frame.pose.x, frame.pose.y, std::isfinite(frame.pose.z) ? frame.pose.z : 0.0,
                double(frame.pose.headingDeg) + frame.sweeperDeg + frame.panDeg};
    return Result::Ok;
}

} // namespace radar::mapapp
