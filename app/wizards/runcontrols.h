#pragma once
// The run page's logic: which of pause / resume / abort may be pressed in each state of the
// procedure, what the status line says, and the time left.

#include "procedurestate.h"

#include <QCoreApplication>
#include <QString>

namespace radar::wizards {

struct RunControls {
    bool pause = false;
    bool resume = false;
    bool abort = false;
    QString status;
};

class RunControlsModel {
    Q_DECLARE_TR_FUNCTIONS(radar::wizards::RunControlsModel)
public:
    static RunControls controls(characterization::ProcedureState state);
    // From the pace so far once a step is done (elapsed / done per step), else from the estimate
    // less the time spent; never below 0. NaN when neither is known.
    static double timeLeftS(int done, int total, double elapsedS, double estimateS);
};

} // namespace radar::wizards
