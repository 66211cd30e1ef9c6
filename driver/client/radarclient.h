#pragma once
// Asynchronous Qt client of the radar server for the GUI: connection with timeout, automatic
// reconnect with backoff, *IDN? check, typed configuration, SCPI errors as signals, and
// continuous streaming by pipelined FETCh:IF? <after_seq> with gap counting.

#include "derivedparams.h"
#include "frame.h"
#include "radarconfig.h"

#include <QByteArray>
#include <QObject>
#include <QString>

#include <functional>
#include <memory>
#include <vector>

namespace radar::client {

class RadarClientPrivate;

class RadarClient : public QObject {
    Q_OBJECT
public:
    enum class State { Disconnected, Connecting, Connected, Lost, Refused, AuthFailed, Incompatible };
    Q_ENUM(State)

    explicit RadarClient(QObject *parent = nullptr);
    ~RadarClient() override;

    void connectToServer(const QString &host, quint16 port, const QString &token = {});
    void disconnectFromServer();
    State state() const;
    QString stateReason() const;
    QString identity() const;

    void setStreaming(bool on);        // INIT:CONT ON + pipelined FETCh:IF? after_seq
    bool isStreaming() const;
    void applyConfig(const radar::RadarConfig &config); // CONF commands, then CONF:ALL?/DER?
    void requestConfig();              // CONF:ALL? and CONF:DER? -> configReceived
    void requestLock();
    void releaseLock();
    void sendCommand(const QString &scpi);
    void query(const QString &scpi, std::function<void(bool ok, const QByteArray &answer, const QString &error)> done);
    // The plain request under the device API (radardevices.h): no commandFailed signal, the
    // SCPI error code handed on (-200 when not connected, -100 when the connection went).
    using RequestDone = std::function<void(bool ok, const QByteArray &answer, int code, const QString &error)>;
    void request(const QString &scpi, bool isQuery, RequestDone done);
    bool lockHeld() const;
    quint64 framesReceived() const;
    quint64 framesMissed() const;

    // Tuning, mainly for tests.
    void setConnectTimeoutMs(int ms);
    void setReconnectDelaysMs(int firstMs, int maxMs);
    void setPipelineDepth(int depth);

signals:
    void stateChanged(radar::client::RadarClient::State state, const QString &reason);
    void framesArrived(const std::vector<radar::Frame> &frames);
    void configReceived(const radar::RadarConfig &config, quint32 configId, const radar::DerivedParams &derived);
    void commandFailed(const QString &command, int code, const QString &message);
    void lockChanged(bool held);
    void gap(quint64 missing);
    // The server wants a token and none was given, or it refused the one given (state
    // AuthFailed, no retry): connect again with a token from the user.
    void tokenNeeded(const QString &reason);

private:
    friend class RadarClientPrivate;
    std::unique_ptr<RadarClientPrivate> d;
};

} // namespace radar::client
