#include "runrecorder.h"

namespace radar::characterize {

bool RunRecorder::create(const std::string &path, const recording::SessionInfo &session, std::string &error)
{
    if (m_recorder.create(path, session)) {
        m_path = path;
        return true;
    }
    error = m_recorder.lastError();
    return false;
}

bool RunRecorder::write(const Frame &frame, client::SyncDevices &devices, std::string &error)
{
    if (!m_configs.count(frame.configId)) {
        std::string json, derived;
        if (!devices.configJson(frame.configId, json, error) || !devices.derivedJson(frame.configId, derived, error)) {
            error = "cannot ask the server for configuration " + std::to_string(frame.configId) + ": " + error;
            return false;
        }
        if (!m_recorder.addConfig(frame.configId, json, derived)) {
            error = m_recorder.failed() ? m_recorder.error() : m_recorder.lastError();
            return false;
        }
        m_configs.emplace(frame.configId, json);
    }
    if (m_recorder.writeFrame(frame))
        return true;
    error = m_recorder.failed() ? m_recorder.error() : m_recorder.lastError();
    return false;
}

bool RunRecorder::annotate(const std::string &kind, const std::string &text, std::int64_t seq, std::string &error)
{
    if (m_recorder.addAnnotation({0, kind, text, seq}))
        return true;
    error = m_recorder.failed() ? m_recorder.error() : m_recorder.lastError();
    return false;
}

const std::string &RunRecorder::configJson(std::uint32_t configId) const
{
    static const std::string none;
    auto it = m_configs.find(configId);
    return it == m_configs.end() ? none : it->second;
}

bool RunRecorder::close(std::string &error)
{
    if (!m_recorder.isOpen())
        return true;
    if (m_recorder.close())
        return true;
    error = m_recorder.error();
    return false;
}

} // namespace radar::characterize
