#pragma once
// Connection dock: address, token, connect/disconnect, the state with its reason, the
// server's identity and the lock with request/release. Driven by a ConnectionModel.

#include "connectionmodel.h"

#include <QWidget>

class QLabel;
class QLineEdit;
class QPushButton;

namespace radar::widgets {

class ConnectionPanel : public QWidget {
    Q_OBJECT
public:
    explicit ConnectionPanel(ConnectionModel *model, QWidget *parent = nullptr);

    void setAddress(const QString &hostPort);
    QString address() const;
    void setIdentity(const QString &identity);
    void setLockHeld(bool held);
    void setLockAvailable(bool available); // false while not connected
    QString stateText() const;

signals:
    void lockRequested();
    void lockReleased();

private:
    void connectClicked();
    void modelChanged();

    ConnectionModel *m_model;
    QLineEdit *m_address;
    QLineEdit *m_token;
    QPushButton *m_connect;
    QPushButton *m_disconnect;
    QLabel *m_state;
    QLabel *m_identity;
    QLabel *m_lock;
    QPushButton *m_request;
    QPushButton *m_release;
    bool m_lockHeld = false;
};

} // namespace radar::widgets
