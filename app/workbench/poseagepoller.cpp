#include "poseagepoller.h"

#include <QPointer>

#include <cmath>

namespace radar::workbench {

namespace {
constexpr int kUndefinedHeader = -113;
}

PoseAgePoller::PoseAgePoller(client::RadarClient *client, Deliver deliver, QObject *parent)
    : QObject(parent)
    , m_client(client)
    , m_deliver(std::move(deliver))
{
    m_timer.setInterval(kIntervalMs);
    connect(&m_timer, &QTimer::timeout, this, &PoseAgePoller::poll);
    connect(m_client, &client::RadarClient::stateChanged, this, [this](client::RadarClient::State s) { onState(s); });
}

void PoseAgePoller::setEnabled(bool on)
{
    if (on)
        m_timer.start();
    else
        m_timer.stop();
}

void PoseAgePoller::onState(client::RadarClient::State state)
{
    if (state == client::RadarClient::State::Connected) {
        m_supported = true; // another server, perhaps a newer one
        m_inFlight = false;
    }
}

void PoseAgePoller::poll()
{
    if (!m_supported || m_inFlight || m_client->state() != client::RadarClient::State::Connected)
        return;
    m_inFlight = true;
    // request(), not query(): an older server's "undefined header" is no error to show the user.
    QPointer<PoseAgePoller> self(this);
    m_client->request(QStringLiteral("POSE:AGE?"), true, [self](bool ok, const QByteArray &answer, int code, const QString &) {
        if (!self)
            return;
        self->m_inFlight = false;
        std::optional<double> age;
        if (ok && parseAnswer(answer, age))
            self->m_deliver(age);
        else if (ok || code == kUndefinedHeader)
            self->m_supported = false; // a server without POSE:AGE?, or one that answers nonsense
    });
}

bool PoseAgePoller::parseAnswer(const QByteArray &answer, std::optional<double> &ageS)
{
    const QByteArray a = answer.trimmed();
    if (a.compare("NAN", Qt::CaseInsensitive) == 0) {
        ageS.reset();
        return true;
    }
    bool ok = false;
    const double v = a.toDouble(&ok); // C locale whatever the environment
    if (!ok || !std::isfinite(v) || v < 0)
        return false;
    ageS = v;
    return true;
}

} // namespace radar::workbench
