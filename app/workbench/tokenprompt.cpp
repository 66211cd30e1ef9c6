#include "tokenprompt.h"

#include "session.h"

#include <QInputDialog>
#include <QLineEdit>

namespace radar::workbench {

TokenPrompt::TokenPrompt(Session *session, QWidget *parentWindow)
    : QObject(parentWindow), m_session(session), m_dialog(new QInputDialog(parentWindow))
{
    m_dialog->setObjectName(QStringLiteral("tokenPrompt"));
    m_dialog->setWindowTitle(tr("Server token"));
    m_dialog->setInputMode(QInputDialog::TextInput);
    m_dialog->setTextEchoMode(QLineEdit::Password);
    m_dialog->setOkButtonText(tr("Connect"));
    connect(session, &Session::tokenRequested, this, &TokenPrompt::ask);
    connect(m_dialog, &QInputDialog::textValueSelected, this, [this](const QString &token) {
        const QString t = token.trimmed();
        if (t.isEmpty())
            return ask(tr("the token is empty"));
        m_session->provideToken(t);
    });
}

// Non-modal to the event loop (open(), not exec()): the session keeps running meanwhile.
void TokenPrompt::ask(const QString &reason)
{
    m_dialog->setLabelText(tr("The radar server %1:%2 asks for a token (%3).\nEnter the first line of its token file:")
                               .arg(m_session->connection()->host())
                               .arg(m_session->connection()->port())
                               .arg(reason));
    m_dialog->setTextValue(QString());
    m_dialog->open();
}

} // namespace radar::workbench
