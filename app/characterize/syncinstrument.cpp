#include "syncinstrument.h"

#include "configjson.h"

namespace radar::characterize {

using characterization::Request;

SyncInstrument::SyncInstrument(client::SyncDevices &devices, RunRecorder &recorder, HandPrompt &hand, bool autoHandSteps)
    : m_devices(devices), m_recorder(recorder), m_hand(hand), m_auto(autoHandSteps)
{
}

void SyncInstrument::failure(const std::string &error, bool refusable, Reply &reply) const
{
    reply.reason = error;
    if (!m_devices.client().isConnected())
        reply.status = Reply::Status::Lost;
    else if (refusable && (error.find("-222,") != std::string::npos || error.find("-241,") != std::string::npos))
        reply.status = Reply::Status::Refused;
    else
        reply.status = Reply::Status::Failed;
}

void SyncInstrument::probe(Reply &reply)
{
    std::string error;
    auto &info = reply.info;
    if (!m_devices.presence(m_presence, error) || !m_devices.configJson(-1, info.configJson, error))
        return failure(error, false, reply);
    info.idn = m_presence.idn;
    const auto errors = fromJsonText(info.configJson, RadarConfig{}, info.config, "the server's CONFigure:ALL? answer");
    if (!errors.empty())
        return failure(errors.front().message, false, reply);
    info.hasPanTilt = m_presence.panTilt;
    info.hasStage = m_presence.stage;
    info.isSimulator = m_presence.simulation;
    info.autoHandSteps = m_auto && m_presence.simulation;
    std::vector<Frame> frames;
    if (!m_devices.collect(FrameKind::If, 1, frames, error))
        return failure(error, false, reply);
    info.startPose = frames.front().pose;
    client::SensorPlacement placed;
    // The simulator's frames carry no pose unless it drives; it says where its sensor stands.
    if (!info.startPose.known() && m_presence.simulation) {
        if (!m_devices.sensorPlacement(placed, error))
            return failure(error, false, reply);
        info.startPose = {static_cast<float>(placed.x), static_cast<float>(placed.y), static_cast<float>(placed.z),
                          static_cast<float>(placed.headingDeg)};
    }
    reply.status = Reply::Status::Done;
}

void SyncInstrument::collect(const Request &request, Reply &reply)
{
    std::vector<Frame> frames;
    std::string error;
    if (!m_devices.collect(FrameKind::If, request.count, frames, error))
        return failure(error, false, reply);
    reply.frames.reserve(frames.size());
    for (const Frame &f : frames) {
        Frame spectrum;
        if (!m_recorder.write(f, m_devices, error))
            return failure("recording stopped: " + error, false, reply);
        if (!m_spectra.toSpectrumFrame(f, m_recorder.configJson(f.configId), spectrum, error))
            return failure(error, false, reply);
        reply.frames.push_back(std::move(spectrum));
    }
    reply.status = Reply::Status::Done;
}

void SyncInstrument::handStep(const Request &request, Reply &reply)
{
    if (m_hand.ask(request.instruction, request.valuePrompt, reply.value) == HandPrompt::Outcome::Done) {
        reply.status = Reply::Status::Done;
        return;
    }
    reply.status = Reply::Status::Cancelled;
    reply.reason = "standard input ended at a hand step (" + request.instruction +
                   "); run it where someone can press Enter, or with --auto on the simulator";
}

void SyncInstrument::begin(const Request &request)
{
    m_reply = {};
    std::string error;
    bool ok = true;
    switch (request.kind) {
    case Request::Kind::Probe:
        return probe(m_reply);
    case Request::Kind::Collect:
        return collect(request, m_reply);
    case Request::Kind::HandStep:
        return handStep(request, m_reply);
    case Request::Kind::MovePanTilt:
        ok = m_devices.movePanTilt(request.panDeg, request.tiltDeg, error);
        break;
    case Request::Kind::MoveStage:
        ok = m_devices.moveStage(request.stageM, error);
        break;
    case Request::Kind::PlaceSensor:
        ok = m_devices.placeSensor({request.x, request.y, request.z, request.headingDeg}, error);
        break;
    case Request::Kind::SetSample:
        ok = m_devices.setSample(request.sample == "NONE" ? std::nullopt : std::optional<std::string>(request.sample), error);
        break;
    }
    if (ok)
        m_reply.status = Reply::Status::Done;
    else
        failure(error, true, m_reply);
}

characterization::Reply::Status SyncInstrument::poll(Reply &reply)
{
    reply = m_reply;
    return reply.status;
}

} // namespace radar::characterize
