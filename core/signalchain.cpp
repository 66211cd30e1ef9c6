#include "signalchain.h"

namespace radar {

SignalChain::SignalChain(const RadarConfig &config)
    : m_processor(config), m_detector(m_processor), m_sweepDetector(m_processor)
{
}

SignalChain::Result SignalChain::run(std::span<const std::int16_t> codes)
{
    Result result;
    result.spectrum = &m_processor.process(codes);
    result.targets = &m_detector.detect(*result.spectrum);
    if (!m_processor.upSweep().db.empty()) {
        m_upTargets = m_sweepDetector.detect(m_processor.upSweep());
        const std::vector<Target> &down = m_sweepDetector.detect(m_processor.downSweep());
        result.moving = pairTriangle(m_upTargets, down, m_processor.derived());
    }
    return result;
}

} // namespace radar
