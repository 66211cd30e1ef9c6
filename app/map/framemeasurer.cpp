#include "framemeasurer.h"

#include <cmath>

namespace radar::mapapp {

FrameMeasurer::FrameMeasurer(bool perRamp)
    : m_perRamp(perRamp),
      m_pipeline([perRamp](RadarConfig c) {
          c.processing.ramps = perRamp ? RampProcessing::PerRamp : RampProcessing::WholeCapture;
          return c;
      })
{
}

bool FrameMeasurer::setConfiguration(std::uint32_t configId, const RadarConfig &config, double binM, std::string &error)
{
    if (!m_pipeline.addConfig(configId, config, error))
        return false;
    if (binM > 0)
        m_recordedBinM[configId] = binM;
    else
        m_recordedBinM.erase(configId);
    return true;
}

void FrameMeasurer::setConfiguration(std::uint32_t configId, const RadarConfig &config, double binM)
{
    std::string ignored; // an invalid configuration stays unknown: its frames are UnknownConfig
    setConfiguration(configId, config, binM, ignored);
}

FrameMeasurer::Result FrameMeasurer::measure(const Frame &frame, mapping::Measurement &out)
{
    if (!frame.pose.known())
        return Result::NoPose;
    return measureAt(frame,
                     {frame.pose.x, frame.pose.y, std::isfinite(frame.pose.z) ? frame.pose.z : 0.0,
                      double(frame.pose.headingDeg) + frame.sweeperDeg + frame.panDeg},
                     out);
}

FrameMeasurer::Result FrameMeasurer::measureAt(const Frame &frame, const mapping::SensorPose &pose,
                                               mapping::Measurement &out)
{
    SpectrumPipeline::Result r;
    if (!m_pipeline.process(frame, r))
        return Result::UnknownConfig;
    double binM = r.binM;
    if (frame.kind == FrameKind::Spectrum) {
        auto recorded = m_recordedBinM.find(frame.configId);
        if (recorded != m_recordedBinM.end())
            binM = recorded->second;
    }
    if (m_calibration) {
        calibrateProfile(*r.db, binM, *m_calibration, out.db, out.binM);
    } else {
        out.db = *r.db;
        out.binM = binM;
    }
    out.pose = pose;
    return Result::Ok;
}

} // namespace radar::mapapp
