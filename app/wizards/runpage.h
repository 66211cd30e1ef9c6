#pragma once
// The run page: the procedure running with a live preview (the beam map filling node by node,
// the range image growing row by row, the materials' spectra, the visibility curve) and the
// current spectrum, progress with the time left, pause / resume / abort, and the hand step
// when one is asked for.

#include "procedurestate.h"

#include <QTimer>
#include <QWizardPage>

class QCustomPlot;
class QGroupBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;

namespace radar::wizards {

class WizardContext;

class RunPage : public QWizardPage {
    Q_OBJECT
public:
    RunPage(WizardContext *context, QWidget *parent = nullptr);
    void initializePage() override;
    bool isComplete() const override;
    void cleanupPage() override;

    QPushButton *pauseButton() const { return m_pause; }
    QPushButton *resumeButton() const { return m_resume; }
    QPushButton *abortButton() const { return m_abort; }
    QString statusText() const;

signals:
    void runFinished(characterization::ProcedureState state);

private:
    void startRun();
    void stateChanged(characterization::ProcedureState state);
    void updateProgress();
    void refreshPreview();
    void showHandStep(const QString &instruction, const QString &valuePrompt);
    void answerHandStep(bool done);

    WizardContext *m_context;
    QCustomPlot *m_preview;
    QCustomPlot *m_spectrum;
    QProgressBar *m_progress;
    QLabel *m_status;
    QLabel *m_step;
    QPushButton *m_pause, *m_resume, *m_abort;
    QGroupBox *m_hand;
    QLabel *m_handText;
    QLineEdit *m_handValue;
    QTimer m_refresh;
    bool m_dirty = false;
    QString m_stepText;
};

} // namespace radar::wizards
