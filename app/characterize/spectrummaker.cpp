#include "spectrummaker.h"

#include "configjson.h"

namespace radar::characterize {

bool SpectrumMaker::toSpectrum(const Frame &ifFrame, const std::string &configJson, Frame &out, std::string &error)
{
    if (ifFrame.kind == FrameKind::Spectrum) {
        out = ifFrame;
        return true;
    }
    auto it = m_processors.find(ifFrame.configId);
    if (it == m_processors.end()) {
        RadarConfig config;
        const auto errors = fromJsonText(configJson, RadarConfig{}, config,
                                         "configuration " + std::to_string(ifFrame.configId));
        if (!errors.empty()) {
            error = errors.front().message;
            return false;
        }
        it = m_processors.emplace(ifFrame.configId, std::make_unique<IfProcessor>(config)).first;
    }
    const Spectrum &s = it->second->process(ifFrame.ifCodes);
    out = ifFrame;
    out.kind = FrameKind::Spectrum;
    out.ifCodes.clear();
    out.spectrumDb = s.db;
    return true;
}

} // namespace radar::characterize
