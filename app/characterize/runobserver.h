#pragma once
// What radar-characterize shows and keeps while a procedure runs: progress on stderr (step,
// percentage, time left; on a terminal one line rewritten, else a line at most every second)
// and every annotation the procedure asks for, stored in the run's recording.

#include "procedureobserver.h"
#include "runrecorder.h"

#include <chrono>
#include <cstdio>
#include <string>

namespace radar::characterize {

class RunObserver : public characterization::ProcedureObserver {
public:
    RunObserver(RunRecorder &recorder, std::FILE *progress, bool quiet);

    void stepStarted(const characterization::StepInfo &step) override;
    void progress(int done, int total) override;
    void annotate(const std::string &text, std::int64_t seq) override;
    void failed(const std::string &reason) override;

    // A recording error met while annotating (the run should stop); empty when none.
    const std::string &recordError() const { return m_recordError; }
    void finishLine();

private:
    void print(int done, int total, bool force);

    using Clock = std::chrono::steady_clock;
    RunRecorder &m_recorder;
    std::FILE *m_out;
    bool m_quiet;
    bool m_tty;
    Clock::time_point m_start = Clock::now();
    Clock::time_point m_lastPrint;
    std::string m_step;
    bool m_pendingLine = false;
    std::string m_recordError;
};

} // namespace radar::characterize
