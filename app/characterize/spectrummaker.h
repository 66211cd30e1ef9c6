#pragma once
// IF frames to SPECTRUM frames with the core's IfProcessor of each frame's own configuration
// (one processor per config_id, made on first use). The live run and `analyse` both go through
// this, so the spectra a report is computed from are the same, bit for bit, in both.

#include "frame.h"
#include "ifprocessor.h"

#include <cstdint>
#include <map>
#include <memory>
#include <string>

namespace radar::characterize {

class SpectrumMaker {
public:
    // `configJson` is the CONFigure:ALL? text of the frame's config_id (a recording's
    // configs.json); it is read the first time that config_id is met.
    bool toSpectrum(const Frame &ifFrame, const std::string &configJson, Frame &out, std::string &error);

private:
    std::map<std::uint32_t, std::unique_ptr<IfProcessor>> m_processors;
};

} // namespace radar::characterize
