#pragma once
// The typed, awaitable device API of the Qt client: move the pan-tilt unit or the linear stage
// and get a signal once it is there, place the simulator's sensor and sample, ask which devices
// the server has, and collect N consecutive frames taken after all of that took effect. The
// wizards use this instead of SCPI strings of their own (the sync client's twin: syncdevices.h).
//
// Every call returns a DeviceCall at once; its finished() signal comes later from the event
// loop (never inside the call), exactly once, with ok() and a one-sentence error(). The caller
// owns the call (parented to the RadarDevices) and deletes it; deleting it early drops the
// outcome (the commands already sent still run on the server).

#include "frame.h"
#include "radarclient.h"

#include <QObject>
#include <QPointer>
#include <QString>
#include <QStringList>
#include <QTimer>

#include <functional>
#include <vector>

namespace radar::client {

// What the server has, from *IDN? and from whether each device's query answers -241.
struct DeviceInfo {
    QString idn;            // the *IDN? answer
    QString model;          // its second field, e.g. "Lambda-SIM"
    bool panTilt = false;   // PTU:PAN / PTU:TILT
    bool stage = false;     // STAGe:POSition
    bool sweeper = false;   // SWEeper:ANGLe
    bool simulation = false; // SIMulation:* (the sim backend)
};

class DeviceCall : public QObject {
    Q_OBJECT
public:
    explicit DeviceCall(QObject *parent = nullptr) : QObject(parent) {}

    bool isFinished() const { return m_finished; }
    bool ok() const { return m_ok; }
    int code() const { return m_code; }            // the SCPI error code of a failure (0 when ok)
    const QString &error() const { return m_error; }
    // What the call gives back: collect's frames, a query's answer (sensorPlacement: "x,y,z,h",
    // configTexts: the CONF:ALL? and CONF:DER? texts), presence's devices.
    const std::vector<Frame> &frames() const { return m_frames; }
    std::vector<Frame> takeFrames() { return std::move(m_frames); }
    const QStringList &texts() const { return m_texts; }
    const DeviceInfo &info() const { return m_info; }
    const std::vector<double> &values() const { return m_values; }

signals:
    void finished();
    // collect: frames in so far of the total asked for.
    void progressed(int done, int total);

private:
    friend class RadarDevices;
    void finish(bool ok, int code = 0, const QString &error = {});

    bool m_finished = false;
    bool m_ok = false;
    int m_code = 0;
    QString m_error;
    QString m_timeoutError; // what the timeout says instead of "no answer", when a step knows more
    std::vector<Frame> m_frames;
    QStringList m_texts;
    DeviceInfo m_info;
    std::vector<double> m_values;
    QTimer *m_timeout = nullptr;
};

class RadarDevices : public QObject {
    Q_OBJECT
public:
    explicit RadarDevices(RadarClient *client, QObject *parent = nullptr);

    RadarClient *client() const { return m_client; }

    DeviceCall *presence();
    // Both axes at once, then *OPC? (waits for the motion), then fresh frames until one carries
    // the commanded angles (as SyncDevices::movePanTilt): *OPC? alone trusts the unit's own word,
    // and a unit that lags or does not move would stamp the wrong angles on every frame of the
    // step. timeoutMs bounds the whole wait; the error then names the angles last reported.
    DeviceCall *movePanTilt(double panDeg, double tiltDeg, int timeoutMs = 30000);
    DeviceCall *moveStage(double positionM, int timeoutMs = 30000);
    // An empty material removes the sample (SIM:SAMP NONE).
    DeviceCall *setSample(const QString &material);
    DeviceCall *placeSensor(double x, double y, double z, double headingDeg);
    // SIM:SENS? (an extension): values() = x, y, z, heading.
    DeviceCall *sensorPlacement();
    // SIM:SCEN with the scene's JSON as a block.
    DeviceCall *loadScene(const QByteArray &sceneJson);
    // texts() = the CONF:ALL? and CONF:DER? answers of configId (< 0: the current one).
    DeviceCall *configTexts(qint64 configId);
    // n consecutive frames of `kind`, each acquired after every earlier command of this client
    // took effect (a MEAS query marks the start, then FETC <seq> frame by frame). Switches
    // continuous acquisition on when it is off.
    DeviceCall *collect(FrameKind kind, int n, int timeoutMs = 60000);

private:
    using Step = std::function<void(DeviceCall *)>;
    DeviceCall *newCall(int timeoutMs);
    // Sends one request; on success runs `next`, on failure finishes the call with `what`.
    void send(DeviceCall *call, const QString &scpi, bool isQuery, const QString &what,
              std::function<void(const QByteArray &answer)> next);
    void probe(DeviceCall *call, const QStringList &queries, int index);
    void awaitMotion(DeviceCall *call, const QString &what, std::function<void()> arrived = {});
    // MEAS:IF? then FETC:IF? <seq> until a frame's angles are (pan, tilt).
    void awaitAngles(DeviceCall *call, double panDeg, double tiltDeg, const QString &what, const QString &query);
    void fetchNext(DeviceCall *call, FrameKind kind, int n);
    bool addFrame(DeviceCall *call, const QByteArray &block);

    QPointer<RadarClient> m_client;
};

} // namespace radar::client
