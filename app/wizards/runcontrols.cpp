#include "runcontrols.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace radar::wizards {

using characterization::ProcedureState;

RunControls RunControlsModel::controls(ProcedureState state)
{
    switch (state) {
    case ProcedureState::Idle: return {false, false, false, tr("Not started")};
    case ProcedureState::Checking: return {true, false, true, tr("Checking the instrument")};
    case ProcedureState::Moving: return {true, false, true, tr("Moving")};
    case ProcedureState::Collecting: return {true, false, true, tr("Collecting frames")};
    case ProcedureState::Analysing: return {false, false, false, tr("Analysing")};
    case ProcedureState::Paused: return {false, true, true, tr("Paused")};
    case ProcedureState::Done: return {false, false, false, tr("Done")};
    case ProcedureState::Failed: return {false, false, false, tr("Failed")};
    case ProcedureState::Aborted: return {false, false, false, tr("Aborted")};
    }
    return {};
}

double RunControlsModel::timeLeftS(int done, int total, double elapsedS, double estimateS)
{
    if (total <= 0)
        return std::numeric_limits<double>::quiet_NaN();
    if (done >= total)
        return 0.0;
    if (done > 0 && elapsedS > 0)
        return elapsedS / done * (total - done);
    if (std::isfinite(estimateS))
        return std::max(0.0, estimateS - elapsedS);
    return std::numeric_limits<double>::quiet_NaN();
}

} // namespace radar::wizards
