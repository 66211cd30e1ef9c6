#include "procedurerunner.h"

namespace radar::wizards {

using characterization::ProcedureState;

ProcedureRunner::ProcedureRunner(std::unique_ptr<characterization::Procedure> procedure, QObject *parent)
    : QObject(parent), m_procedure(std::move(procedure))
{
    m_procedure->setObserver(this);
    m_total = m_procedure->stepCount();
    // A safety net: an instrument that answers without a signal is still polled.
    m_timer.setInterval(20);
    connect(&m_timer, &QTimer::timeout, this, &ProcedureRunner::tick);
}

ProcedureRunner::~ProcedureRunner()
{
    m_procedure->setObserver(nullptr);
}

void ProcedureRunner::start()
{
    if (!m_procedure->start())
        return;
    m_timer.start();
    poke();
}

void ProcedureRunner::pause() { m_procedure->pause(); }

void ProcedureRunner::resume()
{
    m_procedure->resume();
    poke();
}

void ProcedureRunner::abort() { m_procedure->abort(); }

void ProcedureRunner::poke()
{
    QMetaObject::invokeMethod(this, &ProcedureRunner::tick, Qt::QueuedConnection);
}

// A bounded number of steps per call keeps the window responsive with an instrument that
// answers at once (a scripted one, or frames already in).
void ProcedureRunner::tick()
{
    for (int i = 0; i < 64 && m_procedure->step(); ++i) {
    }
    if (m_procedure->finished()) {
        m_timer.stop();
        if (!m_finishedSent) {
            m_finishedSent = true;
            emit finished();
        }
    }
}

double ProcedureRunner::runningSeconds() const
{
    return m_runBeforeS + (m_clockRunning ? m_clock.elapsed() / 1000.0 : 0.0);
}

void ProcedureRunner::stateChanged(ProcedureState state)
{
    const bool running = state != ProcedureState::Paused && !characterization::isFinal(state) && state != ProcedureState::Idle;
    if (running && !m_clockRunning) {
        m_clock.start();
        m_clockRunning = true;
    } else if (!running && m_clockRunning) {
        m_runBeforeS += m_clock.elapsed() / 1000.0;
        m_clockRunning = false;
    }
    emit stateChangedTo(state);
}

void ProcedureRunner::stepStarted(const characterization::StepInfo &step)
{
    emit stepBegan(step.index, step.total, QString::fromStdString(step.description));
}

void ProcedureRunner::stepFinished(const characterization::StepInfo &step)
{
    emit stepEnded(step.index, step.total);
}

void ProcedureRunner::progress(int done, int total)
{
    m_done = done;
    m_total = total;
    emit progressed(done, total);
}

void ProcedureRunner::annotate(const std::string &text, std::int64_t seq)
{
    if (m_annotate)
        m_annotate(text, seq);
}

void ProcedureRunner::failed(const std::string &reason)
{
    emit failedWith(QString::fromStdString(reason));
}

} // namespace radar::wizards
