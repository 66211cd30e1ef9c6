#include "recordsession.h"

#include <nlohmann/json.hpp>

namespace radar::record {
namespace {
constexpr int kMaxTimeouts = 5; // FETCh waits 2 s per try: 10 s without a frame ends recording
}

bool RecordSession::fail(const std::string &message)
{
    m_error = message;
    return false;
}

bool RecordSession::startAcquisition()
{
    std::string answer, error;
    if (m_client.query("INIT:CONT?", answer, error))
        m_wasContinuous = answer == "1" || answer == "ON";
    if (!m_client.command("INIT:CONT ON", error))
        return fail("the server refused continuous acquisition: " + error);
    return true;
}

void RecordSession::restoreAcquisition()
{
    std::string error;
    if (!m_wasContinuous && m_client.isConnected())
        m_client.command("INIT:CONT OFF", error);
}

// Asks for the current configuration; it must be the one the frame was taken with (a change
// takes effect at the next acquisition, so the answer can already be newer).
bool RecordSession::recordCurrentConfig()
{
    std::string all, derived, error;
    if (!m_client.query("CONF:ALL?", all, error) || !m_client.query("CONF:DER?", derived, error))
        return fail("cannot read the server's configuration: " + error);
    const auto json = nlohmann::json::parse(all, nullptr, false);
    if (!json.is_object() || !json.contains("config_id") || !json["config_id"].is_number_unsigned())
        return fail("the server's CONF:ALL? answer has no config_id: " + all.substr(0, 80));
    const auto current = json["config_id"].get<std::uint32_t>();
    if (!m_recorder.addConfig(current, all, derived))
        return fail(m_recorder.lastError());
    return true;
}

bool RecordSession::fetchOne(const RecordLimits &limits, bool &gotFrame)
{
    gotFrame = false;
    const std::string header = limits.spectrum ? "FETC:SPEC?" : "FETC:IF?";
    const std::string line = m_haveSeq ? header + " " + std::to_string(m_lastSeq) : header;
    Frame frame;
    std::string error;
    if (!m_client.queryFrame(line, frame, error)) {
        if (error.rfind("-230", 0) == 0 && m_client.isConnected()) {
            if (++m_timeouts >= kMaxTimeouts)
                return fail("the server sent no frame for " + std::to_string(2 * kMaxTimeouts) + " s");
            return true;
        }
        return fail("lost the server: " + error);
    }
    m_timeouts = 0;
    if (m_haveSeq && frame.seq <= m_lastSeq)
        return true; // the server restarted its count; never record a seq twice
    if (!m_recorder.hasConfig(frame.configId)) {
        if (!recordCurrentConfig())
            return false;
        if (!m_recorder.hasConfig(frame.configId)) {
            // Configuration changed again before we asked: this frame's settings are unknown,
            // so it is skipped (it shows as a gap) rather than recorded with the wrong ones.
            m_haveSeq = true;
            m_lastSeq = frame.seq;
            return true;
        }
    }
    if (!m_recorder.writeFrame(frame))
        return fail(m_recorder.failed() ? m_recorder.error() : m_recorder.lastError());
    m_haveSeq = true;
    m_lastSeq = frame.seq;
    gotFrame = true;
    return true;
}

bool RecordSession::run(const RecordLimits &limits)
{
    using Clock = std::chrono::steady_clock;
    if (!startAcquisition())
        return false;
    const auto start = Clock::now();
    auto lastProgress = start;
    const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
    bool ok = true;
    while (!m_stop.load()) {
        if (limits.frames && m_recorder.framesWritten() >= limits.frames)
            break;
        if (limits.seconds > 0 && elapsed() >= limits.seconds)
            break;
        bool got = false;
        if (!fetchOne(limits, got)) {
            ok = false;
            break;
        }
        if (m_progress && Clock::now() - lastProgress >= std::chrono::seconds(1)) {
            lastProgress = Clock::now();
            m_progress(m_recorder.framesWritten(), m_recorder.framesMissed(), elapsed());
        }
    }
    if (m_progress)
        m_progress(m_recorder.framesWritten(), m_recorder.framesMissed(), elapsed());
    return ok;
}

} // namespace radar::record
