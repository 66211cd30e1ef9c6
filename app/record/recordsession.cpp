#include "recordsession.h"

#include "framecodec.h"
#include "jsonparse.h"

#include <nlohmann/json.hpp>

namespace radar::record {
namespace {
constexpr int kMaxTimeouts = 5; // FETCh waits 2 s per try: 10 s without a frame ends recording
}

bool RecordSession::fail(const std::string &message)
{
    if (m_error.empty())
        m_error = message;
    return false;
}

bool RecordSession::startAcquisition()
{
    std::string answer, error;
    if (m_client.query("INIT:CONT?", answer, error))
        m_wasContinuous = answer == "1" || answer == "ON";
    else
        m_wasContinuous = false;
    // Already running (e.g. the GUI started it, perhaps holding the lock): just fetch.
    if (m_wasContinuous)
        return true;
    if (!m_client.command("INIT:CONT ON", error))
        return fail("the server refused continuous acquisition: " + error);
    return true;
}

void RecordSession::restoreAcquisition()
{
    std::string error;
    if (!m_wasContinuous && m_client.isConnected() && m_inFlight == 0)
        m_client.command("INIT:CONT OFF", error);
}

// Asks for the configuration of a frame by its config_id: the radar may have moved on to a newer
// one since the frame was taken. A server that no longer holds that id (or does not know the
// extension) answers with its current configuration; if that is newer than the frame, the
// frame's configuration stays unknown and handle() skips it (counted as missed).
bool RecordSession::recordConfig(std::uint32_t configId)
{
    std::string all, derived, error;
    std::string allById = "CONF:ALL? ", derivedById = "CONF:DER? ";
    allById += std::to_string(configId);
    derivedById += std::to_string(configId);
    const bool byId = m_client.query(allById, all, error) && m_client.query(derivedById, derived, error);
    if (!byId && !m_client.isConnected())
        return fail("lost the server: " + error);
    if (!byId && (!m_client.query("CONF:ALL?", all, error) || !m_client.query("CONF:DER?", derived, error)))
        return fail("cannot read the server's configuration: " + error);
    nlohmann::json json;
    if (!parseJson(all, json, error, {.root = "CONF:ALL?"}))
        return fail("the server's CONF:ALL? answer is not JSON: " + error);
    // config_id is 32 bits: a larger value must not be cut into another configuration's id.
    if (!json.is_object() || !json.contains("config_id") || !json["config_id"].is_number_unsigned() ||
        json["config_id"].get<std::uint64_t>() > 0xFFFFFFFFu)
        return fail("the server's CONF:ALL? answer has no config_id: " + all.substr(0, 80));
    const std::uint32_t id = json["config_id"].get<std::uint32_t>();
    if (!m_queue->pushConfig(id, all, derived))
        return fail(m_queue->error());
    m_configs.insert(id);
    return true;
}

// Each request carries its own SYST:ERR?, so a fetch that times out (no block, -230) still
// produces exactly one line and the pipeline never loses count.
bool RecordSession::sendFetch()
{
    std::string error;
    if (!m_client.sendLine(m_header + " " + std::to_string(m_requestAfter) + ";:SYST:ERR?", error))
        return fail("lost the server: " + error);
    ++m_requestAfter;
    ++m_inFlight;
    return true;
}

RecordSession::Reply RecordSession::readFetch(Frame &frame)
{
    std::string response, error;
    bool block = false;
    if (!m_client.readResponse(response, block, error)) {
        fail("lost the server: " + error);
        return Reply::Failed;
    }
    const bool isFrame = block;
    std::string errorLine = response;
    if (isFrame) {
        const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t *>(response.data()), response.size());
        if (!decodeFrame(bytes, frame, error)) {
            fail("the server sent a malformed frame: " + error);
            return Reply::Failed;
        }
        if (!m_client.readResponse(errorLine, block, error) || block) {
            fail("lost the server: " + (error.empty() ? std::string("unexpected answer") : error));
            return Reply::Failed;
        }
    }
    --m_inFlight;
    if (isFrame && errorLine.rfind("0,", 0) == 0)
        return Reply::Frame;
    if (errorLine.rfind("-230", 0) == 0)
        return Reply::Timeout;
    fail("the server refused " + m_header + ": " + errorLine);
    return Reply::Failed;
}

// Reads the answers still in flight, keeping their frames when asked.
bool RecordSession::drain(std::vector<Frame> *keep)
{
    while (m_inFlight > 0) {
        Frame frame;
        const Reply r = readFetch(frame);
        if (r == Reply::Failed)
            return false;
        if (r == Reply::Frame && keep)
            keep->push_back(std::move(frame));
    }
    return true;
}

bool RecordSession::handle(Frame &&frame, const RecordLimits &limits)
{
    if (m_haveSeq && frame.seq <= m_lastSeq)
        return true; // a duplicate from a request sent before a gap showed (or a server restart)
    if (limits.frames && m_received >= limits.frames)
        return true;
    // The session's own list, not the recorder's: asking the recorder waits for its lock, which
    // a commit holds for as long as the disk takes.
    if (!m_configs.count(frame.configId)) {
        std::vector<Frame> later;
        if (!drain(&later) || !recordConfig(frame.configId))
            return false;
        if (m_configs.count(frame.configId))
            later.insert(later.begin(), std::move(frame));
        for (Frame &f : later)
            if (!handle(std::move(f), limits))
                return false;
        return true;
    }
    m_haveSeq = true;
    m_lastSeq = frame.seq;
    if (m_requestAfter < m_lastSeq) // fell behind the ring: ask from here on
        m_requestAfter = m_lastSeq;
    if (!m_queue->push(std::move(frame)))
        return fail(m_queue->error());
    ++m_received;
    return true;
}

bool RecordSession::loop(const RecordLimits &limits)
{
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    auto lastProgress = start;
    const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
    // The first frame: the newest one the server holds.
    Frame first;
    std::string error;
    if (!m_client.queryFrame(m_header, first, error))
        return fail("the server sent no frame: " + error);
    if (!handle(std::move(first), limits))
        return false;
    m_requestAfter = m_lastSeq;
    while (!m_stop.load() && !(limits.frames && m_received >= limits.frames) &&
           !(limits.seconds > 0 && elapsed() >= limits.seconds)) {
        while (m_inFlight < limits.pipelineDepth)
            if (!sendFetch())
                return false;
        Frame frame;
        const Reply r = readFetch(frame);
        if (r == Reply::Failed)
            return false;
        if (r == Reply::Timeout) {
            if (++m_timeouts >= kMaxTimeouts * limits.pipelineDepth)
                return fail("the server sent no frame for " + std::to_string(2 * kMaxTimeouts) + " s");
        } else {
            m_timeouts = 0;
            if (!handle(std::move(frame), limits))
                return false;
        }
        if (m_progress && Clock::now() - lastProgress >= std::chrono::seconds(1)) {
            lastProgress = Clock::now();
            m_progress(m_recorder.framesWritten(), m_recorder.framesMissed(), elapsed());
        }
    }
    // Frames that arrive while the pipeline drains are recorded too, up to the frame limit.
    std::vector<Frame> tail;
    if (!drain(&tail))
        return false;
    for (Frame &f : tail)
        if (!handle(std::move(f), limits))
            return false;
    if (m_progress)
        m_progress(m_recorder.framesWritten(), m_recorder.framesMissed(), elapsed());
    return true;
}

bool RecordSession::run(const RecordLimits &limits)
{
    m_header = limits.spectrum ? "FETC:SPEC?" : "FETC:IF?";
    if (!startAcquisition())
        return false;
    recording::FrameWriterQueue queue(m_recorder);
    m_queue = &queue;
    bool ok = loop(limits);
    if (!queue.finish() && ok)
        ok = fail(queue.error());
    m_queue = nullptr;
    return ok;
}

} // namespace radar::record
