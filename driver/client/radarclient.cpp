#include "radarclient.h"

#include "answerkind.h"
#include "answerreader.h"
#include "configjson.h"
#include "jsonparse.h"
#include "framecodec.h"
#include "validation.h"

#include <nlohmann/json.hpp>

#include <QPointer>
#include <QRegularExpression>
#include <QTcpSocket>
#include <QTimer>

#include <deque>

namespace radar::client {

namespace {

// `<code>,"<message>"` as SYSTem:ERRor? answers it.
bool parseErrorLine(const QByteArray &line, int &code, QString &message)
{
    static const QRegularExpression re(QStringLiteral("^(-?\\d+),\"(.*)\"$"));
    auto m = re.match(QString::fromLatin1(line));
    if (!m.hasMatch())
        return false;
    code = m.captured(1).toInt();
    message = m.captured(2).replace(QStringLiteral("\"\""), QStringLiteral("\""));
    return true;
}

bool isErrorQuery(const QString &scpi)
{
    static const QRegularExpression re(QStringLiteral("^\\s*:?SYST(EM)?:ERR(OR)?(:NEXT)?\\?\\s*$"), QRegularExpression::CaseInsensitiveOption);
    return re.match(scpi).hasMatch();
}

QString quoted(const QString &s)
{
    QString q = s;
    q.replace(QLatin1Char('"'), QStringLiteral("\"\""));
    return QLatin1Char('"') + q + QLatin1Char('"');
}

} // namespace

class RadarClientPrivate {
public:
    using Done = std::function<void(bool ok, const QByteArray &answer, int code, const QString &error)>;
    struct Pending {
        QString command;
        bool query = false;
        bool suffix = true;      // ";:SYST:ERR?" appended: one more answer follows
        wire::AnswerKind kind = wire::AnswerKind::Text; // what the query answers first
        bool haveAnswer = false;
        QByteArray answer;
        Done done;
    };

    explicit RadarClientPrivate(RadarClient *q) : q(q), socket(new QTcpSocket(q)), connectTimer(new QTimer(q)), retryTimer(new QTimer(q))
    {
        connectTimer->setSingleShot(true);
        retryTimer->setSingleShot(true);
        QObject::connect(socket, &QTcpSocket::connected, q, [this] { onConnected(); });
        QObject::connect(socket, &QTcpSocket::readyRead, q, [this] { onReadyRead(); });
        QObject::connect(socket, &QTcpSocket::errorOccurred, q, [this](QAbstractSocket::SocketError e) { onSocketError(e); });
        QObject::connect(socket, &QTcpSocket::disconnected, q, [this] { onDisconnected(); });
        QObject::connect(connectTimer, &QTimer::timeout, q, [this] {
            fail(RadarClient::State::Refused, QObject::tr("no answer from %1:%2 within %3 ms").arg(host).arg(port).arg(connectTimeoutMs), true);
        });
        QObject::connect(retryTimer, &QTimer::timeout, q, [this] { attempt(); });
    }

    RadarClient *q;
    QTcpSocket *socket;
    QTimer *connectTimer;
    QTimer *retryTimer;
    QString host;
    quint16 port = 0;
    QString token;
    RadarClient::State state = RadarClient::State::Disconnected;
    QString reason;
    QString identity;
    bool wanted = false;      // the user wants a connection (reconnect when lost)
    bool everConnected = false;
    int connectTimeoutMs = 3000;
    int firstDelayMs = 500, maxDelayMs = 10000, delayMs = 500;
    std::deque<Pending> pending;
    wire::AnswerReader reader;
    std::vector<radar::Frame> batch;

    bool streaming = false;
    int depth = 8;
    int fetchesOut = 0;
    bool haveSeq = false;     // a frame was delivered since connectToServer()
    bool synced = false;      // this connection's first (newest) frame arrived
    quint64 lastSeq = 0;      // last frame delivered
    quint64 nextAfter = 0;    // after_seq of the next fetch to send
    quint64 received = 0, missed = 0;
    radar::RadarConfig config;
    bool lockHeld = false;

    void setState(RadarClient::State s, const QString &why)
    {
        if (state == s && reason == why)
            return;
        state = s;
        reason = why;
        emit q->stateChanged(s, why);
    }

    void attempt()
    {
        if (!wanted)
            return;
        reader.clear();
        pending.clear();
        if (state != RadarClient::State::Lost && state != RadarClient::State::Refused)
            setState(RadarClient::State::Connecting, QObject::tr("connecting to %1:%2").arg(host).arg(port));
        socket->abort();
        socket->connectToHost(host, port);
        connectTimer->start(connectTimeoutMs);
    }

    void scheduleRetry()
    {
        if (!wanted)
            return;
        retryTimer->start(delayMs);
        delayMs = std::min(maxDelayMs, delayMs * 2);
    }

    // Ends the current attempt; retries unless the failure is one a retry cannot fix.
    void fail(RadarClient::State s, const QString &why, bool retry)
    {
        connectTimer->stop();
        failPending(why);
        reader.clear(); // what is left belongs to the connection being dropped
        fetchesOut = 0;
        if (lockHeld) {
            lockHeld = false;
            emit q->lockChanged(false);
        }
        if (!retry)
            wanted = false;
        // The state first: abort() may emit disconnected(), which must not see Connected.
        setState(s, why);
        socket->abort();
        if (retry)
            scheduleRetry();
    }

    void failPending(const QString &why)
    {
        auto list = std::move(pending);
        pending.clear();
        for (auto &p : list) {
            if (p.done)
                p.done(false, {}, -100, why);
        }
    }

    void send(const QString &command, bool query, Done done)
    {
        Pending p;
        p.command = command;
        p.query = query;
        p.suffix = !(query && isErrorQuery(command));
        p.kind = query ? wire::answerKindOf(command.toStdString()) : wire::AnswerKind::Text;
        p.done = std::move(done);
        QByteArray line = command.toLatin1();
        if (p.suffix)
            line += ";:SYST:ERR?";
        line += '\n';
        pending.push_back(std::move(p));
        socket->write(line);
    }

    void onConnected()
    {
        connectTimer->start(connectTimeoutMs); // the *IDN? answer must come in time as well
        send(QStringLiteral("*IDN?"), true, [this](bool ok, const QByteArray &answer, int, const QString &error) {
            if (!ok)
                return fail(RadarClient::State::Incompatible, QObject::tr("*IDN? failed: %1").arg(error), false);
            QStringList fields = QString::fromLatin1(answer).split(QLatin1Char(','));
            if (fields.size() != 4 || !fields[1].startsWith(QLatin1String("Lambda-")))
                return fail(RadarClient::State::Incompatible,
                            QObject::tr("%1:%2 is not a Lambda radar server (*IDN? answered \"%3\")").arg(host).arg(port).arg(QString::fromLatin1(answer.left(80))),
                            false);
            identity = QString::fromLatin1(answer);
            if (token.isEmpty())
                return probeAccess();
            send(QStringLiteral("SYST:AUTH ") + quoted(token), false, [this](bool ok2, const QByteArray &, int, const QString &err) {
                if (!ok2)
                    return needToken(QObject::tr("the server refused the token: %1").arg(err));
                ready();
            });
        });
    }

    // Without a token, one query that needs authentication tells whether the server wants one
    // (a lock holder never refuses queries, so -203 here can only mean that).
    void probeAccess()
    {
        send(QStringLiteral("SYST:LOCK?"), true, [this](bool ok, const QByteArray &, int code, const QString &) {
            if (!ok && code == -203)
                return needToken(QObject::tr("the server needs a token"));
            ready();
        });
    }

    // Retrying with the same token cannot help: stop, and let the user give one.
    void needToken(const QString &why)
    {
        fail(RadarClient::State::AuthFailed, why, false);
        emit q->tokenNeeded(why);
    }

    void ready()
    {
        connectTimer->stop();
        delayMs = firstDelayMs;
        everConnected = true;
        setState(RadarClient::State::Connected, QObject::tr("connected to %1").arg(identity));
        q->requestConfig();
        if (streaming)
            startStreaming();
    }

    void onSocketError(QAbstractSocket::SocketError)
    {
        if (!wanted || state == RadarClient::State::AuthFailed || state == RadarClient::State::Incompatible)
            return;
        bool connected = state == RadarClient::State::Connected;
        fail(connected || everConnected ? RadarClient::State::Lost : RadarClient::State::Refused,
             connected ? withCutOff(QObject::tr("connection lost: %1").arg(socket->errorString()))
                       : QObject::tr("cannot connect to %1:%2: %3").arg(host).arg(port).arg(socket->errorString()),
             true);
    }

    void onDisconnected()
    {
        if (wanted && state == RadarClient::State::Connected)
            fail(RadarClient::State::Lost, withCutOff(QObject::tr("the server closed the connection")), true);
    }

    // A closing connection may cut an answer short: say so, it explains a missing frame.
    QString withCutOff(const QString &why) const
    {
        const std::string cut = reader.cutOffDescription();
        return cut.empty() ? why : QObject::tr("%1 (%2)").arg(why, QString::fromStdString(cut));
    }

    // The kind of answer the oldest pending request waits for: its query's first answer, or
    // the SYST:ERR? line that follows it.
    wire::AnswerKind expected() const
    {
        const Pending &p = pending.front();
        return p.query && !p.haveAnswer ? p.kind : wire::AnswerKind::Text;
    }

    void onReadyRead()
    {
        const QByteArray data = socket->readAll();
        reader.append(data.constData(), static_cast<std::size_t>(data.size()));
        std::string r;
        while (!pending.empty()) {
            const auto result = reader.next(expected(), r);
            if (result == wire::AnswerReader::Result::Incomplete)
                break;
            if (result == wire::AnswerReader::Result::Malformed) {
                // The stream is out of step: the next answer would be read as part of this one.
                fail(RadarClient::State::Lost, QObject::tr("connection dropped: %1").arg(QString::fromStdString(reader.error())), true);
                break;
            }
            handleResponse(QByteArray::fromStdString(r), result == wire::AnswerReader::Result::Block);
        }
        if (pending.empty() && reader.buffered() > wire::AnswerReader::kMaxLineBytes)
            fail(RadarClient::State::Lost, QObject::tr("connection dropped: the server sent more than %1 bytes nobody asked for")
                                               .arg(wire::AnswerReader::kMaxLineBytes), true);
        if (!batch.empty()) {
            std::vector<radar::Frame> frames;
            frames.swap(batch);
            emit q->framesArrived(frames);
        }
    }

    void handleResponse(const QByteArray &r, bool isBlock)
    {
        Pending &p = pending.front();
        int code = 0;
        QString message;
        if (p.query && !p.haveAnswer) {
            // A failed query sends no answer: then its first line is SYST:ERR?'s, with the error.
            if (p.suffix && !isBlock && parseErrorLine(r, code, message) && code != 0)
                return finish(false, {}, code, message);
            p.answer = r;
            p.haveAnswer = true;
            if (!p.suffix)
                return finish(true, p.answer, 0, {});
            return;
        }
        if (!parseErrorLine(r, code, message))
            return finish(false, {}, -100, QObject::tr("unexpected answer \"%1\"").arg(QString::fromLatin1(r.left(60))));
        finish(code == 0, p.answer, code, message);
    }

    void finish(bool ok, QByteArray answer, int code, QString message) // by value: the pending entry goes away
    {
        Pending p = std::move(pending.front());
        pending.pop_front();
        if (p.done)
            p.done(ok, answer, code, message);
    }

    // ---- streaming ----
    // Each (re)connection starts with the newest frame, then pipelines FETC:IF? <after_seq>.
    void startStreaming()
    {
        if (state != RadarClient::State::Connected)
            return;
        send(QStringLiteral("INIT:CONT ON"), false, commandDone(QStringLiteral("INIT:CONT ON")));
        fetchesOut = 0;
        synced = false;
        sendFetch(true);
    }

    void topUp()
    {
        while (streaming && state == RadarClient::State::Connected && synced && fetchesOut < depth)
            sendFetch(false);
    }

    void sendFetch(bool newest)
    {
        ++fetchesOut;
        QString cmd = newest ? QStringLiteral("FETC:IF?") : QStringLiteral("FETC:IF? %1").arg(nextAfter++);
        send(cmd, true, [this, newest](bool ok, const QByteArray &answer, int code, const QString &error) {
            --fetchesOut;
            if (state != RadarClient::State::Connected)
                return;
            if (!ok) {
                if (code != -230 && code != -100)
                    emit q->commandFailed(QStringLiteral("FETC:IF?"), code, error);
                // -230: nothing acquired for 2 s. Once every fetch in flight has timed out, start
                // again from the last frame, so after_seq never runs ahead of the server.
                if (streaming && code == -230 && fetchesOut == 0) {
                    if (!synced)
                        return sendFetch(true);
                    nextAfter = lastSeq;
                    topUp();
                }
                return;
            }
            onFrame(answer, newest);
            topUp();
        });
    }

    void onFrame(const QByteArray &bytes, bool newest)
    {
        radar::Frame frame;
        std::string error;
        std::span<const std::uint8_t> span(reinterpret_cast<const std::uint8_t *>(bytes.constData()), static_cast<std::size_t>(bytes.size()));
        if (!radar::decodeFrame(span, frame, error)) {
            emit q->commandFailed(QStringLiteral("FETC:IF?"), -100, QString::fromStdString("bad frame: " + error));
            return;
        }
        bool resync = newest && !synced;
        synced = true;
        if (haveSeq && frame.seq == lastSeq && resync) {
            nextAfter = lastSeq; // the newest is the one we have (streaming was off): go on from it
            return;
        }
        if (haveSeq && frame.seq <= lastSeq) {
            if (!resync)
                return; // a duplicate answer of a pipelined fetch after a gap
            // The newest frame is older than the last one we had: the server restarted and
            // counts from 1 again. Nothing to count as missed.
        } else if (haveSeq && frame.seq > lastSeq + 1) {
            quint64 gapCount = frame.seq - lastSeq - 1;
            missed += gapCount;
            emit q->gap(gapCount);
        }
        haveSeq = true;
        lastSeq = frame.seq;
        if (resync || nextAfter < lastSeq)
            nextAfter = lastSeq;
        ++received;
        batch.push_back(std::move(frame));
    }

    Done commandDone(const QString &command)
    {
        QPointer<RadarClient> guard(q);
        return [this, guard, command](bool ok, const QByteArray &, int code, const QString &error) {
            if (guard && !ok && state == RadarClient::State::Connected)
                emit q->commandFailed(command, code, error);
        };
    }
};

RadarClient::RadarClient(QObject *parent) : QObject(parent), d(std::make_unique<RadarClientPrivate>(this)) {}

RadarClient::~RadarClient()
{
    d->wanted = false;
    d->pending.clear();
    d->socket->abort();
}

void RadarClient::connectToServer(const QString &host, quint16 port, const QString &token)
{
    d->retryTimer->stop();
    d->host = host;
    d->port = port;
    d->token = token;
    d->wanted = true;
    d->everConnected = false;
    d->haveSeq = false;
    d->delayMs = d->firstDelayMs;
    d->state = State::Disconnected;
    d->attempt();
}

void RadarClient::disconnectFromServer()
{
    d->wanted = false;
    d->retryTimer->stop();
    d->connectTimer->stop();
    d->failPending(tr("disconnected"));
    d->socket->abort();
    if (d->lockHeld) {
        d->lockHeld = false;
        emit lockChanged(false);
    }
    d->setState(State::Disconnected, tr("disconnected"));
}

RadarClient::State RadarClient::state() const { return d->state; }
QString RadarClient::stateReason() const { return d->reason; }
QString RadarClient::identity() const { return d->identity; }
bool RadarClient::isStreaming() const { return d->streaming; }
quint64 RadarClient::framesReceived() const { return d->received; }
quint64 RadarClient::framesMissed() const { return d->missed; }
void RadarClient::setConnectTimeoutMs(int ms) { d->connectTimeoutMs = std::max(100, ms); }
void RadarClient::setPipelineDepth(int depth) { d->depth = std::clamp(depth, 1, 256); }

void RadarClient::setReconnectDelaysMs(int firstMs, int maxMs)
{
    d->firstDelayMs = std::max(10, firstMs);
    d->maxDelayMs = std::max(d->firstDelayMs, maxMs);
    d->delayMs = d->firstDelayMs;
}

void RadarClient::setStreaming(bool on)
{
    if (d->streaming == on)
        return;
    d->streaming = on;
    if (d->state != State::Connected)
        return;
    if (on)
        d->startStreaming();
    else
        d->send(QStringLiteral("INIT:CONT OFF"), false, d->commandDone(QStringLiteral("INIT:CONT OFF")));
}

void RadarClient::applyConfig(const radar::RadarConfig &config)
{
    if (d->state != State::Connected) {
        emit commandFailed(QStringLiteral("CONF"), -200, tr("not connected"));
        return;
    }
    auto errors = radar::validate(config);
    if (!errors.empty()) {
        emit commandFailed(QStringLiteral("CONF"), errors.front().scpiCode, QString::fromStdString(radar::joinMessages(errors)));
        return;
    }
    // One CONF:ALL change (the server's extension): validated once, applied at one acquisition
    // boundary with one config_id, and it carries the settings that have no command of their
    // own (ramps, CFAR kind and cells, pfa, OS rank, band only). The JSON has no quote marks
    // of the SCPI kind, so it goes inside one string parameter as it is.
    sendCommand(QStringLiteral("CONF:ALL '%1'").arg(QString::fromStdString(radar::toJson(config).dump())));
    requestConfig();
}

void RadarClient::requestConfig()
{
    if (d->state != State::Connected)
        return;
    auto configJson = std::make_shared<QByteArray>();
    d->send(QStringLiteral("CONF:ALL?"), true, [this, configJson](bool ok, const QByteArray &answer, int code, const QString &error) {
        if (!ok)
            return emit commandFailed(QStringLiteral("CONF:ALL?"), code, error);
        *configJson = answer;
    });
    d->send(QStringLiteral("CONF:DER?"), true, [this, configJson](bool ok, const QByteArray &, int code, const QString &error) {
        if (!ok)
            return emit commandFailed(QStringLiteral("CONF:DER?"), code, error);
        nlohmann::json j;
        std::string parseError;
        if (!radar::parseJson(configJson->toStdString(), j, parseError, {.root = "CONF:ALL?"}))
            return emit commandFailed(QStringLiteral("CONF:ALL?"), -100, QString::fromStdString(parseError));
        if (!j.is_object() || !j.contains("config_id"))
            return emit commandFailed(QStringLiteral("CONF:ALL?"), -100, tr("the server's configuration is not a JSON object with config_id"));
        quint32 id = j["config_id"].is_number_unsigned() ? j["config_id"].get<quint32>() : 0;
        j.erase("config_id");
        j.erase("step");
        radar::RadarConfig cfg;
        auto errors = radar::fromJson(j, radar::RadarConfig{}, cfg);
        if (!errors.empty())
            return emit commandFailed(QStringLiteral("CONF:ALL?"), -100, QString::fromStdString(radar::joinMessages(errors)));
        d->config = cfg;
        emit configReceived(cfg, id, radar::derive(cfg));
    });
}

void RadarClient::requestLock()
{
    query(QStringLiteral("SYST:LOCK:REQ?"), [this](bool ok, const QByteArray &answer, const QString &error) {
        bool held = ok && answer.trimmed() == "1";
        Q_UNUSED(error); // a failed query was reported through commandFailed already
        if (ok && !held)
            emit commandFailed(QStringLiteral("SYST:LOCK:REQ?"), -203, tr("another connection holds the lock"));
        if (held != d->lockHeld) {
            d->lockHeld = held;
            emit lockChanged(held);
        }
    });
}

void RadarClient::releaseLock()
{
    sendCommand(QStringLiteral("SYST:LOCK:REL"));
    if (d->lockHeld) {
        d->lockHeld = false;
        emit lockChanged(false);
    }
}

void RadarClient::sendCommand(const QString &scpi)
{
    if (d->state != State::Connected) {
        emit commandFailed(scpi, -200, tr("not connected"));
        return;
    }
    d->send(scpi, false, d->commandDone(scpi));
}

void RadarClient::query(const QString &scpi, std::function<void(bool ok, const QByteArray &answer, const QString &error)> done)
{
    if (d->state != State::Connected) {
        if (done)
            done(false, {}, tr("not connected"));
        return;
    }
    QPointer<RadarClient> guard(this);
    d->send(scpi, true, [this, guard, scpi, done](bool ok, const QByteArray &answer, int code, const QString &error) {
        if (!guard)
            return;
        if (!ok && d->state == State::Connected)
            emit commandFailed(scpi, code, error);
        if (done)
            done(ok, answer, ok ? QString() : QStringLiteral("%1,\"%2\"").arg(code).arg(error));
    });
}

void RadarClient::request(const QString &scpi, bool isQuery, RequestDone done)
{
    if (d->state != State::Connected) {
        if (done)
            done(false, {}, -200, tr("not connected"));
        return;
    }
    QPointer<RadarClient> guard(this);
    d->send(scpi, isQuery, [guard, done](bool ok, const QByteArray &answer, int code, const QString &error) {
        if (guard && done)
            done(ok, answer, code, error);
    });
}

bool RadarClient::lockHeld() const { return d->lockHeld; }

} // namespace radar::client
