#pragma once
// Drives a characterization procedure from the Qt event loop: step() whenever the instrument
// has news (poke()) and on a short timer, pause/resume/abort, and the procedure's observer
// calls turned into signals. The time spent running (pauses excluded) gives the time left.

#include "procedure.h"
#include "procedureobserver.h"

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

#include <functional>
#include <memory>

namespace radar::wizards {

class ProcedureRunner : public QObject, public characterization::ProcedureObserver {
    Q_OBJECT
public:
    using Annotate = std::function<void(const std::string &text, std::int64_t seq)>;

    ProcedureRunner(std::unique_ptr<characterization::Procedure> procedure, QObject *parent = nullptr);
    ~ProcedureRunner() override;

    characterization::Procedure *procedure() const { return m_procedure.get(); }
    // Where the annotations go (the run's recording).
    void setAnnotate(Annotate annotate) { m_annotate = std::move(annotate); }

    void start();
    void pause();
    void resume();
    void abort();
    // The instrument has news: step now (from the event loop).
    void poke();

    double runningSeconds() const;
    int done() const { return m_done; }
    int total() const { return m_total; }

    // ProcedureObserver
    void stateChanged(characterization::ProcedureState state) override;
    void stepStarted(const characterization::StepInfo &step) override;
    void stepFinished(const characterization::StepInfo &step) override;
    void progress(int done, int total) override;
    void annotate(const std::string &text, std::int64_t seq) override;
    void failed(const std::string &reason) override;

signals:
    void stateChangedTo(radar::characterization::ProcedureState state);
    void stepBegan(int index, int total, const QString &description);
    void stepEnded(int index, int total);
    void progressed(int done, int total);
    void failedWith(const QString &reason);
    void finished();

private:
    void tick();

    std::unique_ptr<characterization::Procedure> m_procedure;
    Annotate m_annotate;
    QTimer m_timer;
    QElapsedTimer m_clock;
    double m_runBeforeS = 0;   // running time before the latest resume
    bool m_clockRunning = false;
    int m_done = 0, m_total = 0;
    bool m_finishedSent = false;
};

} // namespace radar::wizards
