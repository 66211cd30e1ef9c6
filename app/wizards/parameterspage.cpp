#include "parameterspage.h"

#include "wizardcontext.h"

#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace radar::wizards {

ParametersPage::ParametersPage(WizardContext *context, QWidget *parent) : QWizardPage(parent), m_context(context)
{
    setTitle(tr("Parameters"));
    setSubTitle(tr("The defaults are those of radar-characterize; the run's time follows from them"));
    auto *layout = new QVBoxLayout(this);
    auto *form = new QFormLayout;
    for (const ParametersModel::Field &f : context->parameters.fields()) {
        auto *edit = new QLineEdit(f.value);
        edit->setObjectName(f.key);
        edit->setPlaceholderText(f.hint);
        edit->setToolTip(f.hint);
        connect(edit, &QLineEdit::textChanged, this, &ParametersPage::edited);
        form->addRow(f.label, edit);
        m_edits.push_back(edit);
    }
    layout->addLayout(form);
    m_note = new QLabel;
    m_note->setWordWrap(true);
    layout->addWidget(m_note);
    m_message = new QLabel;
    m_message->setWordWrap(true);
    m_message->setStyleSheet(QStringLiteral("color: #b00020"));
    layout->addWidget(m_message);
    m_estimate = new QLabel;
    m_estimate->setWordWrap(true);
    layout->addWidget(m_estimate);
    layout->addStretch(1);
}

QLineEdit *ParametersPage::field(const QString &key) const
{
    for (QLineEdit *e : m_edits)
        if (e->objectName() == key)
            return e;
    return nullptr;
}

void ParametersPage::initializePage()
{
    // The model may have been set from outside (--characterize's arguments): show it.
    for (QLineEdit *e : m_edits) {
        const QSignalBlocker quiet(e);
        e->setText(m_context->parameters.value(e->objectName()));
    }
    QString note;
    if (m_context->kind == ProcedureKind::Range) {
        QLineEdit *distance = field(QStringLiteral("target-distance"));
        const auto sceneDistance = m_context->sceneTargetDistance();
        if (m_context->check.autoHandSteps && sceneDistance) {
            if (distance->text().isEmpty())
                distance->setText(QString::number(*sceneDistance, 'f', 3));
            note = tr("The simulator's scene puts the target %1 m ahead of the sensor.").arg(*sceneDistance, 0, 'f', 3);
        } else if (m_context->target) {
            note = tr("The check saw the strongest echo at %1 m; type the distance you measured with the tape.").arg(m_context->target->rangeM, 0, 'f', 2);
        }
    }
    const QString material = m_context->sceneMaterial();
    if (m_context->kind == ProcedureKind::Visibility && m_context->check.autoHandSteps && !material.isEmpty())
        field(QStringLiteral("material"))->setText(material);
    m_note->setText(note);
    m_note->setVisible(!note.isEmpty());
    edited();
}

void ParametersPage::edited()
{
    for (QLineEdit *e : m_edits)
        m_context->parameters.setValue(e->objectName(), e->text());
    const QString problem = m_context->parameters.validate();
    m_message->setText(problem);
    if (problem.isEmpty()) {
        const double s = m_context->parameters.estimatedSeconds(m_context->framePeriodS());
        m_estimate->setText(tr("Steps: %1. The run takes about %2.")
                                .arg(m_context->parameters.stepCount())
                                .arg(ParametersModel::formatDuration(s)));
    } else {
        m_estimate->clear();
    }
    emit completeChanged();
}

bool ParametersPage::isComplete() const
{
    return m_context->parameters.validate().isEmpty();
}

QString ParametersPage::message() const
{
    return m_message->text();
}

QString ParametersPage::estimate() const
{
    return m_estimate->text();
}

} // namespace radar::wizards
