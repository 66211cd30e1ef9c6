#pragma once
// The connection's state machine as the user sees it: what the user asked for (connected or
// not), what the link reports, and the retry schedule after a loss. It asks the client to
// connect through signals, so it is tested without a network.

#include <QObject>
#include <QString>
#include <QTimer>

namespace radar::widgets {

enum class LinkState { Disconnected, Connecting, Connected, Lost, Refused, AuthFailed, Incompatible };

class ConnectionModel : public QObject {
    Q_OBJECT
public:
    explicit ConnectionModel(QObject *parent = nullptr);

    // "host:port", "[v6]:port"; false and a message naming what is wrong otherwise.
    static bool parseAddress(const QString &text, QString &host, quint16 &port, QString &error);

    void connectTo(const QString &host, quint16 port, const QString &token);
    void disconnectFrom();
    // What the client reports.
    void onLinkState(LinkState state, const QString &reason);

    LinkState state() const { return m_state; }
    QString reason() const { return m_reason; }
    bool wanted() const { return m_wanted; }
    bool retrying() const { return m_retry.isActive(); }
    int nextRetryMs() const { return m_delayMs; }
    int attempts() const { return m_attempts; }
    QString host() const { return m_host; }
    quint16 port() const { return m_port; }

    QString stateText() const;  // translated, with the reason
    QString bannerText() const; // empty while everything is fine
    static QString stateName(LinkState state);

    // Retry after a loss: first delay, doubled per failed attempt up to the maximum.
    void setRetryDelays(int firstMs, int maxMs);

signals:
    void connectRequested(const QString &host, quint16 port, const QString &token);
    void disconnectRequested();
    void changed();

private:
    void retryNow();
    void scheduleRetry();

    LinkState m_state = LinkState::Disconnected;
    QString m_reason;
    bool m_wanted = false;
    QString m_host;
    quint16 m_port = 0;
    QString m_token;
    QTimer m_retry;
    int m_firstDelayMs = 1000;
    int m_maxDelayMs = 8000;
    int m_delayMs = 1000;
    int m_attempts = 0;
};

} // namespace radar::widgets
