#pragma once
// One characterization procedure as a QWizard: introduction (what you need, a drawing), check,
// parameters with the run's time, the run with its live preview, and the results with their
// exports. startAutomatically() goes through it by itself with the defaults (--characterize).

#include "procedurekind.h"

#include <QPointer>
#include <QWizard>

#include <memory>

namespace radar::client {
class RadarClient;
}

namespace radar::wizards {

class CheckPage;
class IntroPage;
class ParametersPage;
class ResultsPage;
class RunPage;
class WizardContext;

class CharacterizeWizard : public QWizard {
    Q_OBJECT
public:
    enum PageId { Intro, Check, Parameters, Run, Results };

    CharacterizeWizard(ProcedureKind kind, client::RadarClient *client, bool builtInSimulator, QWidget *parent = nullptr);
    ~CharacterizeWizard() override;

    // Goes on by itself as far as it can: waits for the connection, passes each page that is
    // complete, starts the run and shows the results. `arguments` sets parameters by their
    // radar-characterize option names ("--pan -30:30:3 --tilt 0"); false with `error` if not.
    bool startAutomatically(const QString &arguments, QString &error);

    WizardContext *context() const { return m_context.get(); }
    CheckPage *checkPage() const { return m_check; }
    ParametersPage *parametersPage() const { return m_parameters; }
    RunPage *runPage() const { return m_run; }
    ResultsPage *resultsPage() const { return m_results; }

    // The wizard open now, if any (the workbench's --screenshot takes it instead of the window).
    static CharacterizeWizard *openWizard();

    void done(int result) override;

private:
    void advanceIfComplete();

    std::unique_ptr<WizardContext> m_context;
    IntroPage *m_intro;
    CheckPage *m_check;
    ParametersPage *m_parameters;
    RunPage *m_run;
    ResultsPage *m_results;
    static QPointer<CharacterizeWizard> s_open;
};

} // namespace radar::wizards
