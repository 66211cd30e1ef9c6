#include "replaypanel.h"

#include "replaycontroller.h"

#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>

namespace radar::workbench {

ReplayPanel::ReplayPanel(ReplayController *replay, QWidget *parent)
    : QWidget(parent)
    , m_replay(replay)
{
    setObjectName(QStringLiteral("replayPanel"));
    auto *form = new QFormLayout(this);
    auto *title = new QLabel(tr("<b>Replaying a recording</b> (no radar connected)"), this);
    form->addRow(title);
    for (QLabel **l : {&m_file, &m_server, &m_source, &m_position}) {
        *l = new QLabel(this);
        (*l)->setWordWrap(true);
        (*l)->setTextInteractionFlags(Qt::TextSelectableByMouse);
    }
    form->addRow(tr("File"), m_file);
    form->addRow(tr("Recorded from"), m_server);
    form->addRow(tr("Source"), m_source);
    form->addRow(tr("Position"), m_position);
    connect(replay, &ReplayController::progressed, this, [this](double, const QString &text) { m_position->setText(text); });
    refresh();
}

void ReplayPanel::refresh()
{
    const QString path = m_replay->path();
    m_file->setText(QFileInfo(path).fileName());
    m_file->setToolTip(path);
    const QString idn = m_replay->serverIdentity();
    m_server->setText(idn.isEmpty() ? tr("(the recording does not say)") : idn);
    const QString source = m_replay->recordedSource();
    m_source->setText(source.isEmpty() ? tr("(not recorded)") : source);
    m_position->setText(m_replay->positionText());
}

QString ReplayPanel::text() const
{
    return QStringList{m_file->text(), m_server->text(), m_source->text(), m_position->text()}.join(QLatin1Char('\n'));
}

} // namespace radar::workbench
