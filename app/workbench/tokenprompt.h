#pragma once
// Asks for the server's token when the server wants one: a password-echo dialog, so that the
// token never appears on a command line (ps) or on the screen. A wrong token says so and asks
// again; cancelling leaves the connection refused, with the reason in the banner.

#include <QObject>

class QInputDialog;
class QWidget;

namespace radar::workbench {

class Session;

class TokenPrompt : public QObject {
    Q_OBJECT
public:
    TokenPrompt(Session *session, QWidget *parentWindow);

    QInputDialog *dialog() const { return m_dialog; }

private:
    void ask(const QString &reason);

    Session *m_session;
    QInputDialog *m_dialog;
};

} // namespace radar::workbench
