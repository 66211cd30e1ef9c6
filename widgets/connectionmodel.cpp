#include "connectionmodel.h"

#include <QCoreApplication>
#include <QUrl>

namespace radar::widgets {

ConnectionModel::ConnectionModel(QObject *parent)
    : QObject(parent)
{
    m_retry.setSingleShot(true);
    connect(&m_retry, &QTimer::timeout, this, &ConnectionModel::retryNow);
}

bool ConnectionModel::parseAddress(const QString &text, QString &host, quint16 &port, QString &error)
{
    const QString t = text.trimmed();
    const int colon = t.lastIndexOf(QLatin1Char(':'));
    if (t.isEmpty() || colon <= 0 || colon == t.size() - 1) {
        error = tr("Address \"%1\" is not HOST:PORT, e.g. 127.0.0.1:5025").arg(text);
        return false;
    }
    QString h = t.left(colon);
    if (h.startsWith(QLatin1Char('[')) && h.endsWith(QLatin1Char(']')))
        h = h.mid(1, h.size() - 2);
    bool ok = false;
    const uint p = t.mid(colon + 1).toUInt(&ok);
    if (!ok || p < 1 || p > 65535) {
        error = tr("Port \"%1\" is not allowed; use a number 1-65535").arg(t.mid(colon + 1));
        return false;
    }
    if (h.isEmpty() || h.contains(QLatin1Char(' ')) || (h.contains(QLatin1Char(':')) && !t.startsWith('['))) {
        error = tr("Host \"%1\" is not a host name or address (IPv6 goes in brackets: [::1]:5025)").arg(h);
        return false;
    }
    host = h;
    port = static_cast<quint16>(p);
    return true;
}

void ConnectionModel::setRetryDelays(int firstMs, int maxMs)
{
    m_firstDelayMs = qMax(1, firstMs);
    m_maxDelayMs = qMax(m_firstDelayMs, maxMs);
    m_delayMs = m_firstDelayMs;
}

void ConnectionModel::connectTo(const QString &host, quint16 port, const QString &token)
{
    m_host = host;
    m_port = port;
    m_token = token;
    m_wanted = true;
    m_attempts = 1;
    m_delayMs = m_firstDelayMs;
    m_retry.stop();
    emit connectRequested(host, port, token);
    emit changed();
}

void ConnectionModel::disconnectFrom()
{
    m_wanted = false;
    m_retry.stop();
    emit disconnectRequested();
    emit changed();
}

void ConnectionModel::onLinkState(LinkState state, const QString &reason)
{
    m_state = state;
    m_reason = reason;
    switch (state) {
    case LinkState::Connected:
        m_delayMs = m_firstDelayMs;
        m_attempts = 0;
        m_retry.stop();
        break;
    case LinkState::Lost:
    case LinkState::Refused:
        // The server may come back (restart, cable): keep trying while the user wants it.
        if (m_wanted)
            scheduleRetry();
        break;
    case LinkState::AuthFailed:
    case LinkState::Incompatible:
        // Retrying cannot help until the user changes the token or the server.
        m_retry.stop();
        break;
    case LinkState::Disconnected:
    case LinkState::Connecting:
        break;
    }
    emit changed();
}

void ConnectionModel::scheduleRetry()
{
    if (m_retry.isActive())
        return;
    m_retry.start(m_delayMs);
}

void ConnectionModel::retryNow()
{
    if (!m_wanted)
        return;
    ++m_attempts;
    m_delayMs = qMin(m_delayMs * 2, m_maxDelayMs);
    emit connectRequested(m_host, m_port, m_token);
    emit changed();
}

QString ConnectionModel::stateName(LinkState state)
{
    switch (state) {
    case LinkState::Disconnected: return tr("Disconnected");
    case LinkState::Connecting: return tr("Connecting");
    case LinkState::Connected: return tr("Connected");
    case LinkState::Lost: return tr("Connection lost");
    case LinkState::Refused: return tr("Refused");
    case LinkState::AuthFailed: return tr("Authentication failed");
    case LinkState::Incompatible: return tr("Incompatible server");
    }
    return {};
}

QString ConnectionModel::stateText() const
{
    QString text = stateName(m_state);
    if (!m_reason.isEmpty())
        text += QStringLiteral(": ") + m_reason;
    if (m_retry.isActive())
        text += QLatin1Char(' ') + tr("(retrying in %1 s)").arg(m_retry.remainingTime() / 1000.0, 0, 'f', 1);
    return text;
}

QString ConnectionModel::bannerText() const
{
    const QString where = QStringLiteral("%1:%2").arg(m_host).arg(m_port);
    switch (m_state) {
    case LinkState::Lost:
    case LinkState::Refused:
        if (!m_wanted)
            return {};
        return tr("No connection to %1 (%2). Retrying automatically, attempt %3.")
            .arg(where, m_reason.isEmpty() ? stateName(m_state) : m_reason)
            .arg(m_attempts + 1);
    case LinkState::AuthFailed:
        return tr("The server %1 wants the right token (%2). Enter it and connect again.").arg(where, m_reason);
    case LinkState::Incompatible:
        return tr("The server %1 does not speak this protocol (%2).").arg(where, m_reason);
    default:
        return {};
    }
}

} // namespace radar::widgets
