#include "procedure.h"

#include "stepannotation.h"

namespace radar::characterization {

const char *toString(ProcedureState s)
{
    switch (s) {
    case ProcedureState::Idle: return "idle";
    case ProcedureState::Checking: return "checking";
    case ProcedureState::Moving: return "moving";
    case ProcedureState::Collecting: return "collecting";
    case ProcedureState::Analysing: return "analysing";
    case ProcedureState::Paused: return "paused";
    case ProcedureState::Done: return "done";
    case ProcedureState::Failed: return "failed";
    case ProcedureState::Aborted: return "aborted";
    }
    return "idle";
}

Procedure::Procedure(Instrument &instrument) : m_instrument(instrument) {}

bool Procedure::start()
{
    if (m_state != ProcedureState::Idle)
        return false;
    Request probe;
    probe.kind = Request::Kind::Probe;
    issue(probe, Phase::Probe);
    return true;
}

bool Procedure::step()
{
    if (!m_outstanding)
        return false; // idle, paused or finished: nothing to poll
    Reply reply;
    const Reply::Status status = m_instrument.poll(reply);
    if (status == Reply::Status::Pending)
        return false;
    m_outstanding = false;
    reply.status = status;
    handleReply(reply);
    if (!finished())
        issueNext();
    return true;
}

void Procedure::pause()
{
    if (finished() || m_state == ProcedureState::Idle || m_state == ProcedureState::Paused)
        return;
    // The outstanding request is dropped and issued again on resume: a step's frames are
    // always collected whole, after the pause, and a move is repeated harmlessly.
    if (m_outstanding) {
        m_instrument.cancel();
        m_outstanding = false;
    }
    m_resumeState = m_state;
    setState(ProcedureState::Paused);
}

void Procedure::resume()
{
    if (m_state != ProcedureState::Paused)
        return;
    issue(m_current, m_phase);
}

void Procedure::abort()
{
    if (finished() || m_state == ProcedureState::Idle)
        return;
    if (m_outstanding) {
        m_instrument.cancel();
        m_outstanding = false;
    }
    setState(ProcedureState::Aborted);
}

bool Procedure::checkInfo(const InstrumentInfo &, std::string &)
{
    return true;
}

bool Procedure::checkCollected(const std::vector<Frame> &, std::string &)
{
    return true;
}

bool Procedure::replan(int, const Request &, std::vector<Request> &)
{
    return false;
}

bool Procedure::analyse(std::string &)
{
    return true;
}

void Procedure::setState(ProcedureState s)
{
    if (s == m_state)
        return;
    m_state = s;
    if (m_observer)
        m_observer->stateChanged(s);
}

void Procedure::fail(const std::string &reason)
{
    m_failure = reason;
    m_moves.clear();
    setState(ProcedureState::Failed);
    if (m_observer)
        m_observer->failed(reason);
}

void Procedure::issue(const Request &r, Phase phase)
{
    m_current = r;
    m_phase = phase;
    m_outstanding = true;
    setState(phase == Phase::Move      ? ProcedureState::Moving
             : phase == Phase::Collect ? ProcedureState::Collecting
                                       : ProcedureState::Checking);
    m_instrument.begin(r);
}

void Procedure::beginStep()
{
    std::vector<Request> moves;
    planStep(m_stepIndex, moves);
    m_moves.assign(moves.begin(), moves.end());
    m_stepStarted = true;
    if (m_observer)
        m_observer->stepStarted({m_stepIndex, stepCount(), describeStep(m_stepIndex)});
}

// Issues exactly one request, or ends the run.
void Procedure::issueNext()
{
    if (!m_checked) {
        if (m_phase == Phase::Probe && checkFrames() > 0) {
            Request collect;
            collect.kind = Request::Kind::Collect;
            collect.count = checkFrames();
            issue(collect, Phase::CheckCollect);
            return;
        }
        m_checked = true;
    }
    if (!m_stepStarted) {
        if (m_stepIndex >= stepCount()) {
            finishRun();
            return;
        }
        beginStep();
    }
    if (!m_moves.empty()) {
        const Request next = m_moves.front();
        m_moves.pop_front();
        issue(next, Phase::Move);
        return;
    }
    Request collect;
    collect.kind = Request::Kind::Collect;
    collect.count = framesPerStep();
    issue(collect, Phase::Collect);
}

void Procedure::handleReply(Reply &reply)
{
    using Status = Reply::Status;
    if (reply.status == Status::Refused && m_phase == Phase::Move) {
        handleMoveRefused(reply);
        return;
    }
    if (reply.status != Status::Done) {
        std::string reason = reply.reason;
        if (reason.empty())
            reason = reply.status == Status::Cancelled ? "the hand step was not done" : std::string(toString(m_current.kind)) + " failed";
        else if (reply.status == Status::Cancelled)
            reason = "the hand step was not done: " + reason;
        fail(reason);
        return;
    }
    std::string reason;
    switch (m_phase) {
    case Phase::Probe:
        m_info = reply.info;
        if (!checkInfo(m_info, reason)) {
            fail(reason);
            return;
        }
        if (m_observer)
            m_observer->annotate(runAnnotation(), -1);
        break;
    case Phase::CheckCollect:
        if (reply.frames.size() < static_cast<std::size_t>(m_current.count)) {
            fail("only " + std::to_string(reply.frames.size()) + " of " + std::to_string(m_current.count) + " frames arrived for the check");
            return;
        }
        if (!checkCollected(reply.frames, reason)) {
            fail(reason);
            return;
        }
        if (m_observer)
            m_observer->annotate(checkAnnotation(name(), reply.frames), static_cast<std::int64_t>(reply.frames.front().seq));
        m_checked = true;
        break;
    case Phase::Move:
        if (m_current.kind == Request::Kind::HandStep && !m_current.valuePrompt.empty() && reply.value)
            handValue(m_stepIndex, *reply.value);
        break;
    case Phase::Collect: {
        if (reply.frames.size() < static_cast<std::size_t>(m_current.count)) {
            fail("only " + std::to_string(reply.frames.size()) + " of " + std::to_string(m_current.count) + " frames arrived at step " +
                 std::to_string(m_stepIndex + 1) + " (" + describeStep(m_stepIndex) + ")");
            return;
        }
        const std::int64_t seq = static_cast<std::int64_t>(reply.frames.front().seq);
        const std::string text = stepCollected(m_stepIndex, std::move(reply.frames));
        ++m_stepsDone;
        if (m_observer) {
            m_observer->annotate(text, seq);
            m_observer->stepFinished({m_stepIndex, stepCount(), describeStep(m_stepIndex)});
            m_observer->progress(m_stepsDone, stepCount());
        }
        ++m_stepIndex;
        m_stepStarted = false;
        break;
    }
    case Phase::None:
        break;
    }
}

void Procedure::handleMoveRefused(Reply &reply)
{
    std::vector<Request> moves(m_moves.begin(), m_moves.end());
    if (!replan(m_stepIndex, m_current, moves)) {
        fail(reply.reason.empty() ? std::string(toString(m_current.kind)) + " was refused" : reply.reason);
        return;
    }
    m_moves.assign(moves.begin(), moves.end());
}

void Procedure::finishRun()
{
    setState(ProcedureState::Analysing);
    std::string reason;
    if (!analyse(reason)) {
        fail(reason);
        return;
    }
    setState(ProcedureState::Done);
}

} // namespace radar::characterization
