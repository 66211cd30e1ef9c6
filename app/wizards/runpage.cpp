#include "runpage.h"

#include "plotbuilders.h"
#include "runcontrols.h"
#include "wizardcontext.h"

#include "derivedparams.h"

#include <qcustomplot.h>

#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QVBoxLayout>

namespace radar::wizards {

using characterization::ProcedureState;

RunPage::RunPage(WizardContext *context, QWidget *parent) : QWizardPage(parent), m_context(context)
{
    setTitle(tr("Run"));
    setSubTitle(tr("The measurement; every frame goes into the run's recording"));
    auto *layout = new QVBoxLayout(this);
    auto *plots = new QSplitter(Qt::Horizontal);
    m_preview = plots::newPlot();
    m_spectrum = plots::newPlot();
    plots->addWidget(m_preview);
    plots->addWidget(m_spectrum);
    plots->setStretchFactor(0, 3);
    plots->setStretchFactor(1, 2);
    layout->addWidget(plots, 1);

    m_hand = new QGroupBox(tr("Hand step"));
    auto *handLayout = new QHBoxLayout(m_hand);
    m_handText = new QLabel;
    m_handText->setWordWrap(true);
    m_handValue = new QLineEdit;
    auto *done = new QPushButton(tr("Done"));
    auto *decline = new QPushButton(tr("Stop here"));
    handLayout->addWidget(m_handText, 1);
    handLayout->addWidget(m_handValue);
    handLayout->addWidget(done);
    handLayout->addWidget(decline);
    connect(done, &QPushButton::clicked, this, [this] { answerHandStep(true); });
    connect(decline, &QPushButton::clicked, this, [this] { answerHandStep(false); });
    m_hand->hide();
    layout->addWidget(m_hand);

    m_step = new QLabel;
    layout->addWidget(m_step);
    m_progress = new QProgressBar;
    layout->addWidget(m_progress);
    auto *controls = new QHBoxLayout;
    m_status = new QLabel;
    m_status->setWordWrap(true);
    m_pause = new QPushButton(tr("Pause"));
    m_resume = new QPushButton(tr("Resume"));
    m_abort = new QPushButton(tr("Abort"));
    controls->addWidget(m_status, 1);
    controls->addWidget(m_pause);
    controls->addWidget(m_resume);
    controls->addWidget(m_abort);
    layout->addLayout(controls);
    stateChanged(ProcedureState::Idle);

    connect(m_pause, &QPushButton::clicked, this, [this] { m_context->runner->pause(); });
    connect(m_resume, &QPushButton::clicked, this, [this] { m_context->runner->resume(); });
    connect(m_abort, &QPushButton::clicked, this, [this] { m_context->runner->abort(); });
    client::QtInstrument *instrument = m_context->instrument.get();
    connect(instrument, &client::QtInstrument::handStepRequested, this, &RunPage::showHandStep);
    connect(instrument, &client::QtInstrument::handStepClosed, m_hand, &QWidget::hide);
    connect(instrument, &client::QtInstrument::spectrumCollected, this, [this](const Frame &f) {
        plots::spectrum(m_spectrum, f, derive(m_context->config).binM);
    });
    m_refresh.setInterval(250);
    connect(&m_refresh, &QTimer::timeout, this, [this] {
        updateProgress();
        if (m_dirty)
            refreshPreview();
    });
}

void RunPage::initializePage()
{
    startRun();
}

void RunPage::cleanupPage()
{
    if (m_context->runner)
        m_context->runner->abort();
}

void RunPage::startRun()
{
    WizardContext *c = m_context;
    c->runner.reset();
    QString error;
    QString ignored;
    c->recording->close(ignored);
    c->recording = std::make_unique<RunRecording>();
    const QString path = RunRecording::newPath(c->recordingFolder, procedureName(c->kind));
    if (!c->recording->create(path, c->serverIdentity(), c->client ? c->client->stateReason() : QString(), error)) {
        m_status->setText(tr("Cannot create the run's recording %1: %2").arg(path, error));
        return;
    }
    c->instrument->setSink(c->recording.get());
    c->runner = std::make_unique<ProcedureRunner>(c->parameters.makeProcedure(*c->instrument));
    ProcedureRunner *runner = c->runner.get();
    runner->setAnnotate([c](const std::string &text, std::int64_t seq) { c->recording->annotate(text, seq); });
    connect(c->instrument.get(), &client::QtInstrument::replyReady, runner, &ProcedureRunner::poke);
    connect(runner, &ProcedureRunner::stateChangedTo, this, &RunPage::stateChanged);
    connect(runner, &ProcedureRunner::stepBegan, this, [this](int index, int total, const QString &description) {
        m_stepText = tr("Step %1 of %2: %3").arg(index + 1).arg(total).arg(description);
        m_step->setText(m_stepText);
    });
    connect(runner, &ProcedureRunner::stepEnded, this, [this] { m_dirty = true; });
    connect(runner, &ProcedureRunner::failedWith, this, [this](const QString &reason) {
        m_step->setText(tr("Stopped: %1").arg(reason));
    });
    m_progress->setRange(0, std::max(1, runner->total()));
    m_progress->setValue(0);
    m_refresh.start();
    runner->start();
}

void RunPage::stateChanged(ProcedureState state)
{
    const RunControls rc = RunControlsModel::controls(state);
    m_pause->setEnabled(rc.pause);
    m_resume->setEnabled(rc.resume);
    m_abort->setEnabled(rc.abort);
    m_status->setText(rc.status);
    updateProgress();
    if (characterization::isFinal(state)) {
        m_refresh.stop();
        refreshPreview();
        QString ignored;
        m_context->recording->close(ignored);
        emit completeChanged();
        emit runFinished(state);
    }
}

void RunPage::updateProgress()
{
    ProcedureRunner *r = m_context->runner.get();
    if (!r)
        return;
    m_progress->setValue(r->done());
    const double estimate = m_context->parameters.estimatedSeconds(m_context->framePeriodS());
    const double left = RunControlsModel::timeLeftS(r->done(), r->total(), r->runningSeconds(), estimate);
    const RunControls rc = RunControlsModel::controls(r->procedure()->state());
    m_status->setText(characterization::isFinal(r->procedure()->state())
                          ? rc.status
                          : tr("%1 - %2 of %3 steps, %4 left").arg(rc.status).arg(r->done()).arg(r->total()).arg(ParametersModel::formatDuration(left)));
}

void RunPage::refreshPreview()
{
    m_dirty = false;
    const AnyReport report = m_context->report();
    if (auto *b = std::get_if<characterization::BeamReport>(&report)) {
        const auto p = std::get<characterization::BeamParams>(m_context->parameters.params());
        if (p.pan.values().size() > 1 && p.tilt.values().size() > 1)
            plots::beamMap(m_preview, *b, p);
        else
            plots::crossSections(m_preview, *b);
    } else if (auto *r = std::get_if<characterization::RangeReport>(&report)) {
        plots::rangeImage(m_preview, *r);
    } else if (auto *m = std::get_if<characterization::MaterialsReport>(&report)) {
        plots::materialsSpectra(m_preview, *m);
    } else if (auto *v = std::get_if<characterization::VisibilityReport>(&report)) {
        plots::visibilityLevels(m_preview, *v);
    }
}

void RunPage::showHandStep(const QString &instruction, const QString &valuePrompt)
{
    m_handText->setText(instruction);
    m_handValue->setVisible(!valuePrompt.isEmpty());
    m_handValue->setPlaceholderText(valuePrompt);
    m_handValue->clear();
    m_hand->show();
}

void RunPage::answerHandStep(bool done)
{
    std::optional<double> value;
    bool ok = false;
    QString t = m_handValue->text().trimmed();
    t.replace(QLatin1Char(','), QLatin1Char('.'));
    const double v = t.toDouble(&ok);
    if (ok)
        value = v;
    m_context->instrument->answerHandStep(done, value);
}

bool RunPage::isComplete() const
{
    return m_context->runner && m_context->runner->procedure()->finished();
}

QString RunPage::statusText() const
{
    return m_status->text();
}

} // namespace radar::wizards
