#pragma once
// The state machine every characterization procedure shares (beam, range, materials,
// visibility). A run is: Checking (Probe the instrument, then the procedure's check, e.g. find
// the target) -> for each step: Moving (zero or more moves / placements / hand steps) ->
// Collecting (N frames) -> ... -> Analysing -> Done. The subclasses say what the steps are and
// what is measured; this class sequences requests, pause/resume/abort and failures.
//
// How a host drives it (never blocks by itself; one request outstanding at a time):
//   BeamProcedure beam(instrument, params);
//   beam.setObserver(&observer);         // progress, steps, annotations to record, failure
//   beam.start();                        // Idle -> Checking; issues the Probe request
//   while (!beam.finished())             // sync host (CLI): the instrument blocks in begin()
//       beam.step();
//   // GUI host: call step() whenever the instrument has news (a signal) or on a short timer;
//   // each call polls the outstanding request and, once it is done, issues the next.
//   nlohmann::json report = beam.reportJson("run.rlr");
// pause() cancels the outstanding request (Instrument::cancel) and resume() issues it again, so
// a step's frames are always collected whole after the pause and a move is merely repeated;
// finished steps are never touched. abort() cancels the outstanding request (Aborted).
// A Lost or Failed reply, a Cancelled hand step, or a target that cannot be found ends the run
// in Failed with failureReason(). In every final state the steps measured so far stay, and
// report()/reportJson() analyse just those.

#include "instrument.h"
#include "procedureobserver.h"
#include "procedurestate.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

namespace radar::characterization {

class Procedure {
public:
    explicit Procedure(Instrument &instrument);
    virtual ~Procedure() = default;
    Procedure(const Procedure &) = delete;
    Procedure &operator=(const Procedure &) = delete;

    void setObserver(ProcedureObserver *observer) { m_observer = observer; }

    // Idle -> Checking. False (and nothing happens) in any other state.
    bool start();
    // Polls the outstanding request and advances; true when anything changed.
    bool step();
    void pause();
    void resume();
    void abort();

    ProcedureState state() const { return m_state; }
    bool finished() const { return isFinal(m_state); }
    bool paused() const { return m_state == ProcedureState::Paused; }
    const std::string &failureReason() const { return m_failure; }
    const InstrumentInfo &info() const { return m_info; }

    int stepsDone() const { return m_stepsDone; }
    virtual int stepCount() const = 0;
    // Rough duration of the whole run: frames at the configuration's frame period plus moves.
    virtual double estimatedSeconds(double framePeriodS) const = 0;

    // "beam", "range", "materials", "visibility" (cli.md's procedure names).
    virtual const char *name() const = 0;
    // The report (cli.md's keys) of the steps measured so far; `recordingPath` goes in as is.
    virtual nlohmann::json reportJson(const std::string &recordingPath) const = 0;
    // One line per frame of each measured step: the raw per-step values, with a header line.
    virtual std::string csv() const = 0;

protected:
    // Subclass hooks, called from step():
    // After the Probe: false (with reason) stops the run in Failed.
    virtual bool checkInfo(const InstrumentInfo &info, std::string &reason);
    // Frames to collect for the check (0: none) and what to do with them (e.g. find the target).
    virtual int checkFrames() const { return 0; }
    virtual bool checkCollected(const std::vector<Frame> &frames, std::string &reason);
    // The requests that put step `index` in place, before its frames are collected.
    virtual void planStep(int index, std::vector<Request> &moves) = 0;
    // A move of step `index` was Refused: replace the remaining moves (true) or fail (false).
    virtual bool replan(int index, const Request &refused, std::vector<Request> &moves);
    // A HandStep with a valuePrompt was answered with a number.
    virtual void handValue(int /*index*/, double /*value*/) {}
    virtual int framesPerStep() const = 0;
    virtual std::string describeStep(int index) const = 0;
    // The step's frames; returns the step annotation's text (stepannotation.h).
    virtual std::string stepCollected(int index, std::vector<Frame> frames) = 0;
    // The run annotation (parameters), recorded once after the check.
    virtual std::string runAnnotation() const = 0;
    // Every step measured: compute the report; false (with reason) fails the run.
    virtual bool analyse(std::string &reason);

    ProcedureObserver *observer() const { return m_observer; }

private:
    enum class Phase { None, Probe, CheckCollect, Move, Collect };
    void setState(ProcedureState s);
    void fail(const std::string &reason);
    void issueNext();
    void issue(const Request &r, Phase phase);
    void handleReply(Reply &reply);
    void handleMoveRefused(Reply &reply);
    void beginStep();
    void finishRun();

    Instrument &m_instrument;
    ProcedureObserver *m_observer = nullptr;
    ProcedureState m_state = ProcedureState::Idle;
    ProcedureState m_resumeState = ProcedureState::Idle;
    Phase m_phase = Phase::None;
    bool m_outstanding = false;
    bool m_pauseRequested = false;
    bool m_checked = false;
    Request m_current;
    std::deque<Request> m_moves;
    int m_stepIndex = 0;
    int m_stepsDone = 0;
    bool m_stepStarted = false;
    InstrumentInfo m_info;
    std::string m_failure;
};

} // namespace radar::characterization
