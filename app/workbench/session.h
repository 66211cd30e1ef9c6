#pragma once
// The workbench's data wiring, without any window: the embedded radar server (built-in
// simulator or replay), the Qt client, the connection state machine and the live data the
// plots read. Used by the main window, the benchmark mode and the end-to-end tests.

#include "connectionmodel.h"
#include "livedata.h"
#include "options.h"
#include "sinklist.h"

#include "radarclient.h"

#include <QObject>

#include <memory>
#include <optional>

#include "radarserver.h"

namespace radar::workbench {

class MapFeeder;
class PoseAgePoller;
class Recording;
class ReplayController;

class Session : public QObject {
    Q_OBJECT
public:
    explicit Session(QObject *parent = nullptr);
    ~Session() override;

    // Starts the embedded server when the options ask for one, then connects. False and a
    // sentence when the server cannot start (nothing left running then).
    bool start(const Options &options, QString &error);
    void stop();

    // Every frame and configuration, live or replayed, goes to each sink in the order added
    // (the plots' data and the recorder are the first two). The sink must outlive the session
    // or be removed first.
    // A sink added while connected is told the current configuration at once.
    void addSink(widgets::FrameSink *sink);
    void removeSink(widgets::FrameSink *sink) { m_sinks.remove(sink); }
    const SinkList &sinks() const { return m_sinks; }

    widgets::LiveData *data() { return &m_data; }
    widgets::ConnectionModel *connection() { return &m_connection; }
    client::RadarClient *client() { return &m_client; }
    Recording *recording() { return m_recording.get(); }
    // The live map's feeder, made and added to the sinks on the first call (--map).
    MapFeeder *enableMap();
    MapFeeder *map() const { return m_map.get(); }
    ReplayController *replay() { return m_replay.get(); }
    // Leaves the live source and replays a recording instead.
    bool openReplay(const QString &path, QString &error);
    bool embedded() const { return static_cast<bool>(m_server); }
    // The embedded server's counters (acquisitions, held back for a slow reader ...); zeros
    // without one.
    server::ServerStats serverStats() const;
    QString sourceDescription() const { return m_source; }

    void apply(const RadarConfig &config);
    void sendDeviceCommand(const QString &scpi);
    // SIMulation:DRIVe ON/OFF on the connected (simulated) radar.
    void setDrive(bool on);
    // Connects again to the same server with this token (after tokenRequested).
    void provideToken(const QString &token);

    // The newest configuration the server reported.
    const std::optional<RadarConfig> &serverConfig() const { return m_serverConfig; }
    quint32 serverConfigId() const { return m_serverConfigId; }

    static widgets::LinkState toLinkState(client::RadarClient::State state);

signals:
    void serverConfigChanged(const RadarConfig &config, quint32 configId, const DerivedParams &derived);
    void applyFinished(bool ok, const QString &message);
    void deviceCommandFinished(bool ok, const QString &message);
    // The server wants a token (none was given) or refused the one given; `reason` says which.
    void tokenRequested(const QString &reason);
    void message(const QString &text);

private:
    void onState(client::RadarClient::State state, const QString &reason);
    void onConfig(const RadarConfig &config, quint32 configId, const DerivedParams &derived);
    void onFailed(const QString &command, int code, const QString &text);
    void onFrames(const std::vector<Frame> &frames);

    std::unique_ptr<server::RadarServer> m_server;
    client::RadarClient m_client;
    widgets::LiveData m_data;
    widgets::ConnectionModel m_connection;
    std::unique_ptr<Recording> m_recording;
    SinkList m_sinks;
    std::unique_ptr<MapFeeder> m_map;
    std::unique_ptr<PoseAgePoller> m_poseAge; // after m_map and m_client: goes before them
    std::unique_ptr<ReplayController> m_replay;
    std::optional<RadarConfig> m_serverConfig;
    quint32 m_serverConfigId = 0;
    bool m_applyPending = false;
    RadarConfig m_applyRequested;
    bool m_deviceFailed = false;
    bool m_driveOnConnect = false;
    QString m_source;
};

} // namespace radar::workbench
