#include "characterizewizard.h"

#include "checkpage.h"
#include "intropage.h"
#include "parameterspage.h"
#include "resultspage.h"
#include "runpage.h"
#include "wizardcontext.h"

#include <QTimer>

namespace radar::wizards {

QPointer<CharacterizeWizard> CharacterizeWizard::s_open;

CharacterizeWizard::CharacterizeWizard(ProcedureKind kind, client::RadarClient *client, bool builtInSimulator, QWidget *parent)
    : QWizard(parent), m_context(std::make_unique<WizardContext>(kind, client, builtInSimulator))
{
    setWindowTitle(tr("Characterize: %1").arg(procedureTitle(kind)));
    setWizardStyle(QWizard::ModernStyle);
    setOption(QWizard::NoBackButtonOnLastPage);
    setOption(QWizard::NoCancelButtonOnLastPage);
    // Our own words for QWizard's buttons: Qt's translations (qtbase_cs) are often not
    // installed, and the Czech wizard ended in an English "Finish".
    setButtonText(QWizard::BackButton, tr("< &Back"));
    setButtonText(QWizard::NextButton, tr("&Next >"));
    setButtonText(QWizard::FinishButton, tr("&Finish"));
    setButtonText(QWizard::CancelButton, tr("Cancel"));
    m_intro = new IntroPage(m_context.get());
    m_check = new CheckPage(m_context.get());
    m_parameters = new ParametersPage(m_context.get());
    m_run = new RunPage(m_context.get());
    m_results = new ResultsPage(m_context.get());
    setPage(Intro, m_intro);
    setPage(Check, m_check);
    setPage(Parameters, m_parameters);
    setPage(Run, m_run);
    setPage(Results, m_results);
    resize(1150, 800);
    s_open = this;
    // A finished run shows its results at once.
    connect(m_run, &RunPage::runFinished, this, [this](characterization::ProcedureState state) {
        if (state == characterization::ProcedureState::Done && currentId() == Run)
            QTimer::singleShot(0, this, &QWizard::next);
    });
}

CharacterizeWizard::~CharacterizeWizard() = default;

CharacterizeWizard *CharacterizeWizard::openWizard()
{
    return s_open && s_open->isVisible() ? s_open.data() : nullptr;
}

void CharacterizeWizard::done(int result)
{
    if (m_context->runner)
        m_context->runner->abort();
    QWizard::done(result);
}

bool CharacterizeWizard::startAutomatically(const QString &arguments, QString &error)
{
    if (!m_context->parameters.applyArguments(arguments, error))
        return false;
    m_context->automatic = true;
    connect(this, &QWizard::currentIdChanged, this, [this] { QTimer::singleShot(0, this, &CharacterizeWizard::advanceIfComplete); });
    connect(m_check, &CheckPage::checksFinished, this, [this] { QTimer::singleShot(0, this, &CharacterizeWizard::advanceIfComplete); });
    if (m_context->client)
        connect(m_context->client, &client::RadarClient::stateChanged, this, [this] { advanceIfComplete(); });
    QTimer::singleShot(0, this, &CharacterizeWizard::advanceIfComplete);
    return true;
}

void CharacterizeWizard::advanceIfComplete()
{
    const bool connected = m_context->client && m_context->client->state() == client::RadarClient::State::Connected;
    switch (currentId()) {
    case Intro:
        if (connected)
            next();
        break;
    case Check:
        // A check that ran before the connection came up runs again once it is there.
        if (!m_check->checking() && !m_check->isComplete() && connected && !m_context->check.connected)
            m_check->runChecks();
        else if (m_check->isComplete())
            next();
        break;
    case Parameters:
        if (m_parameters->isComplete())
            next();
        break;
    default:
        break;
    }
}

} // namespace radar::wizards
