#include "radardevices.h"

#include "radarclient.h"

#include "framecodec.h"
#include "numbertext.h"

#include <cmath>
#include <span>

namespace radar::client {

namespace {

constexpr int kHardwareMissing = -241;

// Angles on the frame header are float32: a target given in double is met within this (the
// sync client's tolerance, syncdevices.cpp).
constexpr double kAngleToleranceDeg = 0.01;

QString number(double v)
{
    return QString::fromStdString(shortestText(v));
}

QString quoted(const QString &text)
{
    QString q = text;
    q.replace(QLatin1Char('"'), QStringLiteral("\"\""));
    return QLatin1Char('"') + q + QLatin1Char('"');
}

} // namespace

void DeviceCall::finish(bool ok, int code, const QString &error)
{
    if (m_finished)
        return;
    m_finished = true;
    m_ok = ok;
    m_code = ok ? 0 : code;
    m_error = ok ? QString() : error;
    if (m_timeout)
        m_timeout->stop();
    // Always from the event loop, so a caller may connect to finished() after the call returns.
    QMetaObject::invokeMethod(this, [this] { emit finished(); }, Qt::QueuedConnection);
}

RadarDevices::RadarDevices(RadarClient *client, QObject *parent) : QObject(parent), m_client(client) {}

DeviceCall *RadarDevices::newCall(int timeoutMs)
{
    auto *call = new DeviceCall(this);
    if (timeoutMs > 0) {
        call->m_timeout = new QTimer(call);
        call->m_timeout->setSingleShot(true);
        connect(call->m_timeout, &QTimer::timeout, call, [call, timeoutMs] {
            const QString noAnswer = tr("no answer within %1 s").arg(timeoutMs / 1000.0);
            call->finish(false, -230, call->m_timeoutError.isEmpty() ? noAnswer : call->m_timeoutError);
        });
        call->m_timeout->start(timeoutMs);
    }
    return call;
}

void RadarDevices::send(DeviceCall *call, const QString &scpi, bool isQuery, const QString &what,
                        std::function<void(const QByteArray &)> next)
{
    if (!m_client) {
        call->finish(false, -200, tr("%1: no client").arg(what));
        return;
    }
    QPointer<DeviceCall> guard(call);
    m_client->request(scpi, isQuery, [guard, what, next](bool ok, const QByteArray &answer, int code, const QString &error) {
        if (!guard || guard->isFinished())
            return;
        if (!ok) {
            guard->finish(false, code, tr("%1: %2,\"%3\"").arg(what).arg(code).arg(error));
            return;
        }
        if (next)
            next(answer);
    });
}

DeviceCall *RadarDevices::presence()
{
    DeviceCall *call = newCall(10000);
    send(call, QStringLiteral("*IDN?"), true, QStringLiteral("*IDN?"), [this, call](const QByteArray &answer) {
        call->m_info.idn = QString::fromLatin1(answer);
        const QStringList fields = call->m_info.idn.split(QLatin1Char(','));
        call->m_info.model = fields.size() > 1 ? fields[1] : QString();
        probe(call, {QStringLiteral("PTU:PAN?"), QStringLiteral("STAG:POS?"), QStringLiteral("SWE:ANGL?"), QStringLiteral("SIM:SCEN?")}, 0);
    });
    return call;
}

// One device query after the other: an answer means the device is there, -241 that it is not.
void RadarDevices::probe(DeviceCall *call, const QStringList &queries, int index)
{
    if (index >= queries.size()) {
        call->finish(true);
        return;
    }
    QPointer<DeviceCall> guard(call);
    m_client->request(queries[index], true, [this, guard, queries, index](bool ok, const QByteArray &, int code, const QString &error) {
        if (!guard || guard->isFinished())
            return;
        if (!ok && code != kHardwareMissing) {
            guard->finish(false, code, tr("%1: %2,\"%3\"").arg(queries[index]).arg(code).arg(error));
            return;
        }
        bool *flags[] = {&guard->m_info.panTilt, &guard->m_info.stage, &guard->m_info.sweeper, &guard->m_info.simulation};
        *flags[index] = ok;
        probe(guard, queries, index + 1);
    });
}

void RadarDevices::awaitMotion(DeviceCall *call, const QString &what, std::function<void()> arrived)
{
    send(call, QStringLiteral("*OPC?"), true, what, [call, what, arrived](const QByteArray &answer) {
        if (answer.trimmed() == "1" && arrived)
            arrived();
        else if (answer.trimmed() == "1")
            call->finish(true);
        else
            call->finish(false, -100, tr("%1: *OPC? answered \"%2\"").arg(what, QString::fromLatin1(answer.left(40))));
    });
}

DeviceCall *RadarDevices::movePanTilt(double panDeg, double tiltDeg, int timeoutMs)
{
    DeviceCall *call = newCall(timeoutMs);
    const QString what = tr("the pan-tilt unit's move to pan %1 deg, tilt %2 deg").arg(number(panDeg), number(tiltDeg));
    send(call, QStringLiteral("PTU:PAN ") + number(panDeg), false, what, [this, call, what, panDeg, tiltDeg](const QByteArray &) {
        send(call, QStringLiteral("PTU:TILT ") + number(tiltDeg), false, what, [this, call, what, panDeg, tiltDeg](const QByteArray &) {
            awaitMotion(call, what, [this, call, what, panDeg, tiltDeg] { awaitAngles(call, panDeg, tiltDeg, what, QStringLiteral("MEAS:IF?")); });
        });
    });
    return call;
}

// The measurement query's frame starts after *OPC? answered, so it is the first that can show
// the arrival; the frames after it follow in the ring until the call's timeout.
void RadarDevices::awaitAngles(DeviceCall *call, double panDeg, double tiltDeg, const QString &what, const QString &query)
{
    send(call, query, true, what, [this, call, panDeg, tiltDeg, what](const QByteArray &block) {
        Frame f;
        std::string error;
        std::span<const std::uint8_t> span(reinterpret_cast<const std::uint8_t *>(block.constData()), static_cast<std::size_t>(block.size()));
        if (!decodeFrame(span, f, error))
            return call->finish(false, -100, tr("%1 could not be checked on a frame: %2").arg(what, QString::fromStdString(error)));
        if (std::fabs(f.panDeg - panDeg) <= kAngleToleranceDeg && std::fabs(f.tiltDeg - tiltDeg) <= kAngleToleranceDeg)
            return call->finish(true);
        // Said if the timeout comes first: the unit lags, slips or ignores the command.
        const double waitedS = call->m_timeout ? call->m_timeout->interval() / 1000.0 : 0.0;
        call->m_timeoutError = tr("the pan-tilt unit reported pan %1 deg, tilt %2 deg on frame %3, %4 s after it was told to move to pan %5 deg, tilt %6 deg")
                                   .arg(QString::number(f.panDeg, 'f', 2), QString::number(f.tiltDeg, 'f', 2))
                                   .arg(f.seq)
                                   .arg(waitedS)
                                   .arg(number(panDeg), number(tiltDeg));
        awaitAngles(call, panDeg, tiltDeg, what, QStringLiteral("FETC:IF? %1").arg(f.seq));
    });
}

DeviceCall *RadarDevices::moveStage(double positionM, int timeoutMs)
{
    DeviceCall *call = newCall(timeoutMs);
    const QString what = tr("the linear stage's move to %1 m").arg(number(positionM));
    send(call, QStringLiteral("STAG:POS ") + number(positionM), false, what, [this, call, what](const QByteArray &) {
        awaitMotion(call, what);
    });
    return call;
}

DeviceCall *RadarDevices::setSample(const QString &material)
{
    DeviceCall *call = newCall(10000);
    const QString arg = material.isEmpty() ? QStringLiteral("NONE") : quoted(material);
    send(call, QStringLiteral("SIM:SAMP ") + arg, false, tr("the simulator's sample %1").arg(arg),
         [call](const QByteArray &) { call->finish(true); });
    return call;
}

DeviceCall *RadarDevices::placeSensor(double x, double y, double z, double headingDeg)
{
    DeviceCall *call = newCall(10000);
    const QString args = number(x) + QLatin1Char(',') + number(y) + QLatin1Char(',') + number(z) + QLatin1Char(',') + number(headingDeg);
    send(call, QStringLiteral("SIM:SENS ") + args, false, tr("the simulator's sensor placement (%1)").arg(args),
         [call](const QByteArray &) { call->finish(true); });
    return call;
}

DeviceCall *RadarDevices::sensorPlacement()
{
    DeviceCall *call = newCall(10000);
    send(call, QStringLiteral("SIM:SENS?"), true, QStringLiteral("SIM:SENS?"), [call](const QByteArray &answer) {
        const QList<QByteArray> parts = answer.trimmed().split(',');
        std::vector<double> v;
        for (const QByteArray &p : parts) {
            double d = 0;
            if (!parseNumber(p.trimmed().toStdString(), d))
                break;
            v.push_back(d);
        }
        if (v.size() != 4 || parts.size() != 4)
            return call->finish(false, -100, tr("SIM:SENS? answered \"%1\", not four numbers x,y,z,heading").arg(QString::fromLatin1(answer.left(60))));
        call->m_values = v;
        call->finish(true);
    });
    return call;
}

DeviceCall *RadarDevices::loadScene(const QByteArray &sceneJson)
{
    DeviceCall *call = newCall(10000);
    const QByteArray len = QByteArray::number(sceneJson.size());
    const QString block = QStringLiteral("#%1%2").arg(len.size()).arg(QString::fromLatin1(len)) + QString::fromUtf8(sceneJson);
    send(call, QStringLiteral("SIM:SCEN ") + block, false, tr("loading the simulator's scene"), [call](const QByteArray &) { call->finish(true); });
    return call;
}

DeviceCall *RadarDevices::configTexts(qint64 configId)
{
    DeviceCall *call = newCall(10000);
    const QString suffix = configId < 0 ? QString() : QStringLiteral(" %1").arg(configId);
    send(call, QStringLiteral("CONF:ALL?") + suffix, true, QStringLiteral("CONF:ALL?") + suffix, [this, call, suffix](const QByteArray &json) {
        call->m_texts << QString::fromUtf8(json);
        send(call, QStringLiteral("CONF:DER?") + suffix, true, QStringLiteral("CONF:DER?") + suffix, [call](const QByteArray &derived) {
            call->m_texts << QString::fromUtf8(derived);
            call->finish(true);
        });
    });
    return call;
}

bool RadarDevices::addFrame(DeviceCall *call, const QByteArray &block)
{
    Frame f;
    std::string error;
    std::span<const std::uint8_t> span(reinterpret_cast<const std::uint8_t *>(block.constData()), static_cast<std::size_t>(block.size()));
    if (!decodeFrame(span, f, error)) {
        call->finish(false, -100, tr("a frame could not be read: %1").arg(QString::fromStdString(error)));
        return false;
    }
    call->m_frames.push_back(std::move(f));
    return true;
}

DeviceCall *RadarDevices::collect(FrameKind kind, int n, int timeoutMs)
{
    DeviceCall *call = newCall(timeoutMs);
    if (n <= 0) {
        call->finish(false, -224, tr("collect needs a frame count of at least 1, got %1").arg(n));
        return call;
    }
    const bool spectrum = kind == FrameKind::Spectrum;
    const QString what = tr("collecting %1 frames").arg(n);
    send(call, QStringLiteral("INIT:CONT?"), true, what, [this, call, spectrum, kind, n, what](const QByteArray &cont) {
        auto measure = [this, call, spectrum, kind, n, what](const QByteArray &) {
            send(call, spectrum ? QStringLiteral("MEAS:SPEC?") : QStringLiteral("MEAS:IF?"), true, what,
                 [this, call, kind, n](const QByteArray &block) {
                     if (addFrame(call, block))
                         fetchNext(call, kind, n);
                 });
        };
        if (cont.trimmed() == "1")
            measure({});
        else
            send(call, QStringLiteral("INIT:CONT ON"), false, what, measure);
    });
    return call;
}

void RadarDevices::fetchNext(DeviceCall *call, FrameKind kind, int n)
{
    emit call->progressed(static_cast<int>(call->m_frames.size()), n);
    if (static_cast<int>(call->m_frames.size()) >= n) {
        call->finish(true);
        return;
    }
    const QString fetch = kind == FrameKind::Spectrum ? QStringLiteral("FETC:SPEC? %1") : QStringLiteral("FETC:IF? %1");
    send(call, fetch.arg(call->m_frames.back().seq), true, tr("collecting %1 frames").arg(n), [this, call, kind, n](const QByteArray &block) {
        if (addFrame(call, block))
            fetchNext(call, kind, n);
    });
}

} // namespace radar::client
