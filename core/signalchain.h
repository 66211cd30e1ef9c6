#pragma once
// The whole core chain for one capture: IF processing, detection and, for the triangle
// pattern, up/down pairing into range and radial speed. What the server's processing thread,
// the simulator's tests and the tools run.

#include "detector.h"
#include "ifprocessor.h"
#include "target.h"
#include "trianglepairing.h"

#include <cstdint>
#include <span>
#include <vector>

namespace radar {

class SignalChain {
public:
    explicit SignalChain(const RadarConfig &config);

    struct Result {
        const Spectrum *spectrum = nullptr;
        const std::vector<Target> *targets = nullptr;
        std::vector<MovingTarget> moving; // triangle pattern in per-ramp mode only
    };
    Result run(std::span<const std::int16_t> codes);

    const IfProcessor &processor() const { return m_processor; }
    const DerivedParams &derived() const { return m_processor.derived(); }

private:
    IfProcessor m_processor;
    Detector m_detector;
    Detector m_sweepDetector; // on up/down sweep spectra
    std::vector<Target> m_upTargets;
};

} // namespace radar
