#include "runobserver.h"

#include "stepannotation.h"

#include <unistd.h>

namespace radar::characterize {

RunObserver::RunObserver(RunRecorder &recorder, std::FILE *progress, bool quiet)
    : m_recorder(recorder), m_out(progress), m_quiet(quiet), m_tty(::isatty(::fileno(progress)) == 1)
{
}

void RunObserver::stepStarted(const characterization::StepInfo &step)
{
    m_step = step.description;
    if (step.index == 0)
        m_start = Clock::now(); // the check before the first step does not count for the estimate
}

void RunObserver::progress(int done, int total)
{
    print(done, total, done == total);
}

void RunObserver::print(int done, int total, bool force)
{
    if (m_quiet || total <= 0)
        return;
    const auto now = Clock::now();
    if (!force && !m_tty && now - m_lastPrint < std::chrono::seconds(1))
        return;
    m_lastPrint = now;
    const double elapsed = std::chrono::duration<double>(now - m_start).count();
    const double left = done > 0 ? elapsed / done * (total - done) : 0.0;
    std::fprintf(m_out, "%sstep %d/%d (%.1f%%) %s, %.0f s left%s", m_tty ? "\r\033[K" : "", done, total,
                 100.0 * done / total, m_step.c_str(), left, m_tty ? "" : "\n");
    std::fflush(m_out);
    m_pendingLine = m_tty;
}

void RunObserver::finishLine()
{
    if (m_pendingLine)
        std::fputc('\n', m_out);
    m_pendingLine = false;
}

void RunObserver::annotate(const std::string &text, std::int64_t seq)
{
    std::string error;
    if (!m_recorder.annotate(characterization::kAnnotationKind, text, seq, error) && m_recordError.empty())
        m_recordError = error;
}

void RunObserver::failed(const std::string &)
{
    finishLine();
}

} // namespace radar::characterize
