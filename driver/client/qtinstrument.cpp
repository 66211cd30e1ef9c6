#include "qtinstrument.h"

#include "radarclient.h"

#include "configjson.h"

namespace radar::client {

using characterization::Request;

namespace {
constexpr int kRefused = -222, kHardwareMissing = -241;
} // namespace

QtInstrument::QtInstrument(RadarDevices *devices, QObject *parent) : QObject(parent), m_devices(devices) {}

QtInstrument::~QtInstrument()
{
    delete m_call;
}

const std::string &QtInstrument::configJson(std::uint32_t configId) const
{
    static const std::string none;
    auto it = m_configs.find(configId);
    return it == m_configs.end() ? none : it->second.json;
}

void QtInstrument::done(Reply::Status status, const QString &reason)
{
    m_reply.status = status;
    if (!reason.isEmpty())
        m_reply.reason = reason.toStdString();
    emit replyReady();
}

void QtInstrument::failed(DeviceCall *call, bool refusable)
{
    const bool connected = m_devices && m_devices->client() && m_devices->client()->state() == RadarClient::State::Connected;
    if (!connected)
        return done(Reply::Status::Lost, call->error());
    if (refusable && (call->code() == kRefused || call->code() == kHardwareMissing))
        return done(Reply::Status::Refused, call->error());
    done(Reply::Status::Failed, call->error());
}

// The one device call in flight: a newer one (or cancel) drops the older one's outcome.
DeviceCall *QtInstrument::track(DeviceCall *call)
{
    if (m_call)
        m_call->deleteLater(); // perhaps inside its own finished()
    m_call = call;
    return call;
}

void QtInstrument::begin(const Request &request)
{
    m_request = request;
    m_reply = {};
    if (!m_devices) {
        m_reply.status = Reply::Status::Lost;
        m_reply.reason = tr("the radar client is gone").toStdString();
        return;
    }
    DeviceCall *call = nullptr;
    switch (request.kind) {
    case Request::Kind::Probe:
        return probe();
    case Request::Kind::Collect:
        return collect(request.count);
    case Request::Kind::HandStep:
        m_handOpen = true;
        emit handStepRequested(QString::fromStdString(request.instruction), QString::fromStdString(request.valuePrompt));
        return;
    case Request::Kind::MovePanTilt:
        call = m_devices->movePanTilt(request.panDeg, request.tiltDeg, m_moveTimeoutMs);
        break;
    case Request::Kind::MoveStage:
        call = m_devices->moveStage(request.stageM, m_moveTimeoutMs);
        break;
    case Request::Kind::PlaceSensor:
        call = m_devices->placeSensor(request.x, request.y, request.z, request.headingDeg);
        break;
    case Request::Kind::SetSample:
        call = m_devices->setSample(request.sample == "NONE" ? QString() : QString::fromStdString(request.sample));
        break;
    }
    track(call);
    connect(call, &DeviceCall::finished, this, [this, call] {
        if (call != m_call)
            return;
        if (call->ok())
            done(Reply::Status::Done);
        else
            failed(call, true);
    });
}

characterization::Reply::Status QtInstrument::poll(characterization::Reply &reply)
{
    reply = m_reply;
    return m_reply.status;
}

void QtInstrument::cancel()
{
    if (m_call)
        m_call->deleteLater();
    m_call = nullptr;
    m_collected.clear();
    m_reply = {};
    if (m_handOpen) {
        m_handOpen = false;
        emit handStepClosed();
    }
}

void QtInstrument::answerHandStep(bool ok, std::optional<double> value)
{
    if (!m_handOpen)
        return;
    m_handOpen = false;
    emit handStepClosed();
    m_reply.value = value;
    if (ok)
        done(Reply::Status::Done);
    else
        done(Reply::Status::Cancelled, tr("declined in the wizard (%1)").arg(QString::fromStdString(m_request.instruction)));
}

void QtInstrument::probe()
{
    DeviceCall *call = track(m_devices->presence());
    connect(call, &DeviceCall::finished, this, [this, call] {
        if (call != m_call)
            return;
        if (!call->ok())
            return failed(call, false);
        auto &info = m_reply.info;
        const DeviceInfo &d = call->info();
        info.idn = d.idn.toStdString();
        info.hasPanTilt = d.panTilt;
        info.hasStage = d.stage;
        info.isSimulator = d.simulation;
        info.autoHandSteps = m_auto && d.simulation;
        probeConfig();
    });
}

void QtInstrument::probeConfig()
{
    DeviceCall *call = track(m_devices->configTexts(-1));
    connect(call, &DeviceCall::finished, this, [this, call] {
        if (call != m_call)
            return;
        if (!call->ok())
            return failed(call, false);
        auto &info = m_reply.info;
        info.configJson = call->texts().value(0).toStdString();
        const auto errors = fromJsonText(info.configJson, RadarConfig{}, info.config, "the server's CONFigure:ALL? answer");
        if (!errors.empty())
            return done(Reply::Status::Failed, QString::fromStdString(errors.front().message));
        probePose();
    });
}

// The sensor's pose at the start: from a fresh frame, else (the simulator stamps none unless
// it drives) from where the simulator says its sensor stands.
void QtInstrument::probePose()
{
    DeviceCall *call = track(m_devices->collect(FrameKind::If, 1));
    connect(call, &DeviceCall::finished, this, [this, call] {
        if (call != m_call)
            return;
        if (!call->ok())
            return failed(call, false);
        auto &info = m_reply.info;
        info.startPose = call->frames().front().pose;
        if (info.startPose.known() || !info.isSimulator)
            return done(Reply::Status::Done);
        DeviceCall *place = track(m_devices->sensorPlacement());
        connect(place, &DeviceCall::finished, this, [this, place] {
            if (place != m_call)
                return;
            if (!place->ok())
                return failed(place, false);
            const auto &v = place->values();
            m_reply.info.startPose = {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]), static_cast<float>(v[3])};
            done(Reply::Status::Done);
        });
    });
}

void QtInstrument::collect(int count)
{
    DeviceCall *call = track(m_devices->collect(FrameKind::If, count));
    connect(call, &DeviceCall::progressed, this, &QtInstrument::collectProgress);
    connect(call, &DeviceCall::finished, this, [this, call] {
        if (call != m_call)
            return;
        if (!call->ok())
            return failed(call, false);
        m_collected = call->takeFrames();
        processCollected();
    });
}

// Every configuration the frames were taken with is fetched once (the recording stores it and
// the processor is made from it), then the frames go to the sink and become spectra.
void QtInstrument::processCollected()
{
    for (const Frame &f : m_collected) {
        if (m_configs.count(f.configId))
            continue;
        const std::uint32_t id = f.configId;
        DeviceCall *call = track(m_devices->configTexts(id));
        connect(call, &DeviceCall::finished, this, [this, call, id] {
            if (call != m_call)
                return;
            if (!call->ok())
                return failed(call, false);
            m_configs[id] = {call->texts().value(0).toStdString(), call->texts().value(1).toStdString()};
            processCollected();
        });
        return;
    }
    std::vector<Frame> frames;
    frames.reserve(m_collected.size());
    std::string error;
    for (const Frame &f : m_collected) {
        const ConfigTexts &texts = m_configs[f.configId];
        if (m_sink && !m_sink->write(f, texts.json, texts.derived, error))
            return done(Reply::Status::Failed, tr("recording stopped: %1").arg(QString::fromStdString(error)));
        Frame spectrum;
        if (!m_spectra.toSpectrumFrame(f, texts.json, spectrum, error))
            return done(Reply::Status::Failed, QString::fromStdString(error));
        frames.push_back(std::move(spectrum));
    }
    m_collected.clear();
    if (!frames.empty())
        emit spectrumCollected(frames.back());
    m_reply.frames = std::move(frames);
    done(Reply::Status::Done);
}

} // namespace radar::client
