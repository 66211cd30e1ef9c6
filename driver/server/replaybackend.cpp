#include "replaybackend.h"

#include "configjson.h"
#include "replaysource.h"
#include "validation.h"

#include <nlohmann/json.hpp>

#include <iostream>

namespace radar::server {

ReplayBackend::ReplayBackend(std::string path, bool fast) : m_path(std::move(path)), m_fast(fast) {}

ReplayBackend::~ReplayBackend() = default;

bool ReplayBackend::open(std::string &error)
{
    if (m_path.empty()) {
        error = "--backend replay needs --recording FILE";
        return false;
    }
    m_source = std::make_unique<recording::ReplaySource>();
    if (!m_source->open(m_path, error))
        return false;
    if (m_source->frameCount() == 0) {
        error = "recording " + m_path + " holds no frames";
        return false;
    }
    m_source->setLoop(true);
    m_source->setMonotonic(true);
    m_source->setAsFastAsPossible(m_fast);
    m_source->play();
    return true;
}

bool ReplayBackend::configOf(std::uint32_t recordedId, RadarConfig &out, std::string &error)
{
    auto it = m_configs.find(recordedId);
    if (it != m_configs.end()) {
        out = it->second;
        return true;
    }
    const recording::ConfigRecord *record = m_source->config(recordedId);
    if (!record) {
        error = "recording has no configuration " + std::to_string(recordedId);
        return false;
    }
    // fromJsonText ignores config_id and step (informative keys) and never throws on bad text.
    auto errors = fromJsonText(record->json, RadarConfig{}, out, "JSON");
    if (!errors.empty()) {
        error = "configuration " + std::to_string(recordedId) + " of the recording: " + joinMessages(errors);
        return false;
    }
    m_configs.emplace(recordedId, out);
    return true;
}

// A recording with a time jump plays on with the jump shortened; say so once, not per frame.
void ReplayBackend::logNoticeOnce()
{
    if (m_noticeLogged || m_source->shortenedSteps() == 0)
        return;
    m_noticeLogged = true;
    std::cerr << "lambda-radard: " << m_source->notice() << std::endl;
}

bool ReplayBackend::acquire(AcquireContext &context, std::vector<std::int16_t> &codes, std::string &error)
{
    // Spectrum frames are skipped: the server recomputes spectra from the IF it serves.
    for (int tries = 0; tries < 10000; ++tries) {
        Frame frame;
        if (!m_source->waitFrame(frame, 1'000'000'000)) {
            error = m_source->atEnd() ? "recording ended: " + m_source->error() : "no frame from the recording within 1 s";
            return false;
        }
        logNoticeOnce();
        if (frame.kind != FrameKind::If)
            continue;
        RadarConfig config;
        if (!configOf(frame.configId, config, error))
            return false;
        codes = std::move(frame.ifCodes);
        codes.resize(static_cast<std::size_t>(config.adc.samples), 0);
        context.recordedConfig = config;
        context.recordedTimeNs = frame.tNs;
        context.pose = frame.pose;
        context.panDeg = frame.panDeg;
        context.tiltDeg = frame.tiltDeg;
        context.sweeperDeg = frame.sweeperDeg;
        return true;
    }
    error = "the recording holds no IF frames to serve";
    return false;
}

} // namespace radar::server
