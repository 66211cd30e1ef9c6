#include "scriptedinstrument.h"

#include "configjson.h"

#include <nlohmann/json.hpp>

namespace radar::characterization::test {

ScriptedInstrument::ScriptedInstrument()
{
    info.idn = "IGEP,Lambda-SIM,0,test";
    info.config = RadarConfig{};
    info.configJson = toJson(info.config).dump();
    info.hasPanTilt = true;
    spectrum = [](const DeviceState &) { return std::vector<float>(145, -70.0f); };
}

void ScriptedInstrument::begin(const Request &request)
{
    const int index = static_cast<int>(log.size());
    log.push_back(request);
    if (index == loseAt) {
        m_reply = {};
        m_reply.status = Reply::Status::Lost;
        m_reply.reason = "the connection to 127.0.0.1:5025 was lost (connection reset by peer)";
    } else if (auto it = overrides.find(index); it != overrides.end()) {
        m_reply = it->second;
    } else {
        m_reply = answer(request);
    }
    m_pending = true;
    m_polls = 0;
}

Reply::Status ScriptedInstrument::poll(Reply &reply)
{
    if (!m_pending)
        return Reply::Status::Pending;
    if (m_polls++ < pendingPolls)
        return Reply::Status::Pending;
    m_pending = false;
    reply = m_reply;
    return m_reply.status;
}

Reply ScriptedInstrument::answer(const Request &r)
{
    Reply reply;
    reply.status = Reply::Status::Done;
    switch (r.kind) {
    case Request::Kind::Probe:
        reply.info = info;
        break;
    case Request::Kind::Collect:
        for (int i = 0; i < r.count; ++i) {
            Frame f;
            f.seq = ++seq;
            f.kind = FrameKind::Spectrum;
            f.panDeg = static_cast<float>(devices.panDeg);
            f.tiltDeg = static_cast<float>(devices.tiltDeg);
            f.spectrumDb = spectrum(devices);
            recorded[f.seq] = f;
            reply.frames.push_back(f);
        }
        break;
    case Request::Kind::MovePanTilt:
        devices.panDeg = r.panDeg;
        devices.tiltDeg = r.tiltDeg;
        break;
    case Request::Kind::MoveStage:
        devices.stageM = r.stageM;
        break;
    case Request::Kind::PlaceSensor:
        devices.x = r.x, devices.y = r.y, devices.z = r.z, devices.headingDeg = r.headingDeg;
        break;
    case Request::Kind::SetSample:
        devices.sample = r.sample;
        break;
    case Request::Kind::HandStep:
        break;
    }
    return reply;
}

std::vector<float> targetSpectrum(int bins, int bin, double levelDb)
{
    std::vector<float> s(static_cast<std::size_t>(bins), -70.0f);
    s.at(static_cast<std::size_t>(bin)) = static_cast<float>(levelDb);
    return s;
}

} // namespace radar::characterization::test
