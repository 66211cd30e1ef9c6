#include "connectionpanel.h"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTimer>

namespace radar::widgets {

ConnectionPanel::ConnectionPanel(ConnectionModel *model, QWidget *parent)
    : QWidget(parent)
    , m_model(model)
    , m_address(new QLineEdit(this))
    , m_token(new QLineEdit(this))
    , m_connect(new QPushButton(tr("Connect"), this))
    , m_disconnect(new QPushButton(tr("Disconnect"), this))
    , m_state(new QLabel(this))
    , m_identity(new QLabel(tr("unknown"), this))
    , m_lock(new QLabel(this))
    , m_request(new QPushButton(tr("Request lock"), this))
    , m_release(new QPushButton(tr("Release lock"), this))
{
    m_address->setPlaceholderText(tr("host:port, e.g. 127.0.0.1:5025"));
    m_token->setEchoMode(QLineEdit::Password);
    m_token->setPlaceholderText(tr("only if the server asks for one"));
    m_state->setWordWrap(true);
    m_identity->setWordWrap(true);
    m_identity->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_request->setToolTip(tr("Exclusive control: other clients cannot change the configuration"));
    auto *form = new QFormLayout(this);
    form->addRow(tr("Address"), m_address);
    form->addRow(tr("Token"), m_token);
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(m_connect);
    buttons->addWidget(m_disconnect);
    form->addRow(QString(), buttons);
    form->addRow(tr("State"), m_state);
    form->addRow(tr("Server"), m_identity);
    auto *lockButtons = new QHBoxLayout;
    lockButtons->addWidget(m_request);
    lockButtons->addWidget(m_release);
    form->addRow(tr("Lock"), m_lock);
    form->addRow(QString(), lockButtons);

    connect(m_connect, &QPushButton::clicked, this, &ConnectionPanel::connectClicked);
    connect(m_address, &QLineEdit::returnPressed, this, &ConnectionPanel::connectClicked);
    connect(m_disconnect, &QPushButton::clicked, m_model, &ConnectionModel::disconnectFrom);
    connect(m_request, &QPushButton::clicked, this, &ConnectionPanel::lockRequested);
    connect(m_release, &QPushButton::clicked, this, &ConnectionPanel::lockReleased);
    connect(m_model, &ConnectionModel::changed, this, &ConnectionPanel::modelChanged);
    // The retry countdown in the state text moves on its own.
    auto *tick = new QTimer(this);
    connect(tick, &QTimer::timeout, this, [this] {
        if (m_model->retrying())
            modelChanged();
    });
    tick->start(500);
    setLockHeld(false);
    modelChanged();
}

void ConnectionPanel::connectClicked()
{
    QString host, error;
    quint16 port = 0;
    if (!ConnectionModel::parseAddress(m_address->text(), host, port, error)) {
        m_state->setText(error);
        m_state->setStyleSheet(QStringLiteral("color: #b00000;"));
        return;
    }
    m_model->connectTo(host, port, m_token->text().trimmed());
}

void ConnectionPanel::modelChanged()
{
    const LinkState s = m_model->state();
    // Connected needs no reason: the server's identity is shown below.
    m_state->setText(s == LinkState::Connected ? ConnectionModel::stateName(s) : m_model->stateText());
    const bool bad = s == LinkState::Lost || s == LinkState::Refused || s == LinkState::AuthFailed || s == LinkState::Incompatible;
    m_state->setStyleSheet(bad ? QStringLiteral("color: #b00000;") : (s == LinkState::Connected ? QStringLiteral("color: #006000;") : QString()));
    m_disconnect->setEnabled(m_model->wanted());
    setLockAvailable(s == LinkState::Connected);
}

void ConnectionPanel::setAddress(const QString &hostPort) { m_address->setText(hostPort); }
QString ConnectionPanel::address() const { return m_address->text(); }
QString ConnectionPanel::stateText() const { return m_state->text(); }

void ConnectionPanel::setIdentity(const QString &identity)
{
    m_identity->setText(identity.isEmpty() ? tr("unknown") : identity);
}

void ConnectionPanel::setLockHeld(bool held)
{
    m_lockHeld = held;
    m_lock->setText(held ? tr("held by this workbench") : tr("not held"));
    setLockAvailable(m_model->state() == LinkState::Connected);
}

void ConnectionPanel::setLockAvailable(bool available)
{
    m_request->setEnabled(available && !m_lockHeld);
    m_release->setEnabled(available && m_lockHeld);
}

} // namespace radar::widgets
