#include "session.h"

#include "mapfeeder.h"
#include "poseagepoller.h"
#include "recording.h"
#include "replaycontroller.h"

#include "radarserver.h"

#include "configjson.h"

#include <nlohmann/json.hpp>

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace radar::workbench {
namespace {
constexpr int kPipelineDepth = 8;      // the module's 250 frames/s
constexpr int kFastPipelineDepth = 64; // a few hundred kB of frames in flight at most
QString defaultScene()
{
    // The build tree and an installed tree both keep resources/ beside the program's folder.
    const QString app = QCoreApplication::applicationDirPath();
    for (const QString &candidate : {app + "/../resources/scenes/default.json", app + "/../../resources/scenes/default.json",
                                     app + "/../share/radar-workbench/scenes/default.json",
                                     QStringLiteral(RADAR_WORKBENCH_SOURCE_DIR "/resources/scenes/default.json")})
        if (QFileInfo(candidate).isReadable())
            return QDir::cleanPath(candidate);
    return {}; // the server falls back to its built-in scene
}
} // namespace

Session::Session(QObject *parent)
    : QObject(parent)
    , m_recording(std::make_unique<Recording>())
    , m_replay(std::make_unique<ReplayController>(&m_sinks))
{
    m_sinks.add(&m_data);
    m_sinks.add(m_recording.get());
    m_client.setReconnectDelaysMs(1000, 8000);
    m_connection.setRetryDelays(1000, 8000);
    connect(&m_client, &client::RadarClient::stateChanged, this, &Session::onState);
    connect(&m_client, &client::RadarClient::configReceived, this, &Session::onConfig);
    connect(&m_client, &client::RadarClient::commandFailed, this, &Session::onFailed);
    connect(&m_client, &client::RadarClient::framesArrived, this, &Session::onFrames);
    connect(&m_client, &client::RadarClient::tokenNeeded, this, &Session::tokenRequested);
    connect(&m_connection, &widgets::ConnectionModel::connectRequested, this,
            [this](const QString &host, quint16 port, const QString &token) {
                using S = client::RadarClient::State;
                // The client retries a lost or refused connection on the same schedule by
                // itself; a second attempt on top would only abort its own.
                const bool clientRetrying = m_client.state() == S::Lost || m_client.state() == S::Refused;
                if (m_connection.attempts() > 1 && clientRetrying)
                    return;
                m_data.resetCounters();
                m_client.connectToServer(host, port, token);
            });
    connect(&m_connection, &widgets::ConnectionModel::disconnectRequested, &m_client, &client::RadarClient::disconnectFromServer);
}

Session::~Session()
{
    stop();
    if (m_map)
        m_sinks.remove(m_map.get());
}

MapFeeder *Session::enableMap()
{
    if (!m_map) {
        m_map = std::make_unique<MapFeeder>();
        addSink(m_map.get());
        m_poseAge = std::make_unique<PoseAgePoller>(&m_client, [this](std::optional<double> ageS) { m_map->noteServerPoseAge(ageS); });
        m_poseAge->setEnabled(true);
    }
    return m_map.get();
}

bool Session::start(const Options &options, QString &error)
{
    QString host = options.host;
    quint16 port = options.port;
    if (options.source == Options::Source::Replay)
        return openReplay(options.replayPath, error);
    if (options.source == Options::Source::BuiltInSim) {
        server::ServerOptions so;
        so.host = "127.0.0.1";
        so.port = 0;
        so.quiet = true;
        so.fast = options.fast;
        so.simulatedTime = options.fast; // cli.md: a fast drive follows its trajectory frame by frame
        // ... and the simulator waits for the workbench rather than run ahead of it: every frame
        // of a fast drive reaches the map (the workbench reads slower than the simulator runs).
        so.paceToReaders = options.fast;
        so.backend = "sim";
        so.scenePath = (options.scenePath.isEmpty() ? defaultScene() : options.scenePath).toStdString();
        m_source = so.scenePath.empty() ? tr("built-in simulator")
                                        : tr("built-in simulator, scene %1").arg(QFileInfo(QString::fromStdString(so.scenePath)).fileName());
        m_server = std::make_unique<server::RadarServer>(so);
        std::string why;
        if (!m_server->start(why)) {
            m_server.reset();
            error = tr("The built-in radar server did not start: %1").arg(QString::fromStdString(why));
            return false;
        }
        host = QStringLiteral("127.0.0.1");
        port = m_server->port();
    } else {
        m_source = tr("radar server %1:%2").arg(host).arg(port);
    }
    m_driveOnConnect = options.drive;
    // Thousands of frames a second (--fast): more fetches in flight, so one read of the socket
    // brings many frames and the GUI thread wakes once for them, not once a frame.
    m_client.setPipelineDepth(options.fast ? kFastPipelineDepth : kPipelineDepth);
    // The client starts streaming (and asks for the configuration) as soon as it is connected.
    m_client.setStreaming(true);
    m_connection.connectTo(host, port, options.token);
    return true;
}

server::ServerStats Session::serverStats() const
{
    return m_server ? m_server->stats() : server::ServerStats{};
}

bool Session::openReplay(const QString &path, QString &error)
{
    if (!m_replay->open(path, error))
        return false;
    if (m_connection.wanted())
        m_connection.disconnectFrom();
    m_data.resetCounters();
    m_source = tr("replay of %1").arg(QFileInfo(path).fileName());
    emit message(m_source);
    return true;
}

void Session::stop()
{
    m_recording->stop();
    m_connection.disconnectFrom();
    if (m_server) {
        m_server->stop();
        m_server.reset();
    }
}

widgets::LinkState Session::toLinkState(client::RadarClient::State state)
{
    using S = client::RadarClient::State;
    using L = widgets::LinkState;
    switch (state) {
    case S::Disconnected: return L::Disconnected;
    case S::Connecting: return L::Connecting;
    case S::Connected: return L::Connected;
    case S::Lost: return L::Lost;
    case S::Refused: return L::Refused;
    case S::AuthFailed: return L::AuthFailed;
    case S::Incompatible: return L::Incompatible;
    }
    return L::Disconnected;
}

void Session::onState(client::RadarClient::State state, const QString &reason)
{
    m_connection.onLinkState(toLinkState(state), reason);
    if (state == client::RadarClient::State::Connected && m_driveOnConnect) {
        m_driveOnConnect = false; // --drive starts it once; the dock's buttons do the rest
        setDrive(true);
    }
    if (state != client::RadarClient::State::Connected && m_applyPending) {
        m_applyPending = false;
        emit applyFinished(false, tr("the connection ended before the radar answered"));
    }
}

void Session::onConfig(const RadarConfig &config, quint32 configId, const DerivedParams &derived)
{
    m_sinks.setConfiguration(config, configId, derived);
    const bool changed = !m_serverConfig || *m_serverConfig != config || configId != m_serverConfigId;
    m_serverConfig = config;
    m_serverConfigId = configId;
    if (m_applyPending) {
        m_applyPending = false;
        // The server may take a command and still run something else (a setting it does not
        // have): say which fields did not arrive instead of claiming success.
        const nlohmann::json asked = toJson(m_applyRequested), runs = toJson(config);
        static const QStringList localKeys{"ramps", "cfar_kind", "guard_cells", "training_cells", "pfa", "os_rank", "band_only"};
        QStringList kept, local;
        for (auto it = asked.begin(); it != asked.end(); ++it) {
            const QString key = QString::fromStdString(it.key());
            if (key == QLatin1String("step") || runs.value(it.key(), nlohmann::json()) == it.value())
                continue;
            (localKeys.contains(key) ? local : kept) << key;
        }
        if (!kept.isEmpty())
            emit applyFinished(false, tr("the radar runs config_id %1 but kept its own value of %2")
                                          .arg(configId)
                                          .arg(kept.join(QStringLiteral(", "))));
        else if (!local.isEmpty())
            emit applyFinished(true, tr("the radar runs it as config_id %1; %2 apply to the workbench's own processing "
                                        "only (the server has no command for them)")
                                         .arg(configId)
                                         .arg(local.join(QStringLiteral(", "))));
        else
            emit applyFinished(true, tr("the radar runs it as config_id %1").arg(configId));
    }
    if (changed)
        emit serverConfigChanged(config, configId, derived);
}

void Session::onFailed(const QString &command, int code, const QString &text)
{
    const QString sentence = tr("%1 (error %2, command %3)").arg(text).arg(code).arg(command);
    const QString upper = command.trimmed().toUpper();
    if (m_applyPending && upper.startsWith(QLatin1String("CONF"))) {
        m_applyPending = false;
        emit applyFinished(false, sentence);
        return;
    }
    if (upper.startsWith(QLatin1String("PTU")) || upper.startsWith(QLatin1String("SWE")) || upper.startsWith(QLatin1String("STAG"))) {
        m_deviceFailed = true;
        emit deviceCommandFinished(false, sentence);
        return;
    }
    emit message(sentence);
}

void Session::onFrames(const std::vector<Frame> &frames)
{
    m_sinks.pushFrames(frames);
}

void Session::setDrive(bool on)
{
    // Errors (no simulator, no trajectory) come back through commandFailed as a message.
    m_client.sendCommand(on ? QStringLiteral("SIM:DRIV ON") : QStringLiteral("SIM:DRIV OFF"));
    emit message(on ? tr("Simulated drive started") : tr("Simulated drive stopped"));
}

void Session::addSink(widgets::FrameSink *sink)
{
    if (!sink || m_sinks.contains(sink))
        return;
    m_sinks.add(sink);
    if (m_serverConfig)
        sink->setConfiguration(*m_serverConfig, m_serverConfigId, derive(*m_serverConfig));
}

void Session::apply(const RadarConfig &config)
{
    m_applyPending = true;
    m_applyRequested = config;
    // What the server cannot hold, the workbench's processing does.
    m_data.setLocalProcessing(widgets::LiveData::localPart(config));
    m_client.applyConfig(config);
}

void Session::provideToken(const QString &token)
{
    m_connection.connectTo(m_connection.host(), m_connection.port(), token);
}

void Session::sendDeviceCommand(const QString &scpi)
{
    m_deviceFailed = false;
    m_client.sendCommand(scpi);
    // The protocol answers commands only with errors: ask *OPC? (which also waits for the
    // motion) so success is known too. Answers come in order, so a failure is known by then.
    m_client.query(QStringLiteral("*OPC?"), [this, scpi](bool ok, const QByteArray &, const QString &error) {
        if (m_deviceFailed)
            return;
        if (ok)
            emit deviceCommandFinished(true, tr("done: %1").arg(scpi));
        else if (!error.isEmpty())
            emit deviceCommandFinished(false, error);
    });
}

} // namespace radar::workbench
