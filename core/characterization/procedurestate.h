#pragma once

namespace radar::characterization {

// A procedure's states (QGroundControl-style: explicit, each entered by one event).
enum class ProcedureState {
    Idle,        // built, not started
    Checking,    // probing the instrument, finding the target
    Moving,      // a device move, sensor placement, sample change or hand step is outstanding
    Collecting,  // frames of a step are being collected
    Analysing,   // every step measured; the report is being computed
    Paused,      // between two requests; resume() goes on with the next
    Done,        // report complete
    Failed,      // stopped on an error (failureReason()); measured steps kept
    Aborted,     // stopped by abort(); measured steps kept
};

const char *toString(ProcedureState state);
inline bool isFinal(ProcedureState s)
{
    return s == ProcedureState::Done || s == ProcedureState::Failed || s == ProcedureState::Aborted;
}

} // namespace radar::characterization
