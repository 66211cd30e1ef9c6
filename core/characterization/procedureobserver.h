#pragma once
// What a procedure tells its host while it runs. Every call comes from inside the procedure's
// start() / step() / pause() / resume() / abort(), on the host's thread; none may call back
// into the procedure except to read it (state(), progress figures).

#include "procedurestate.h"

#include <cstdint>
#include <string>

namespace radar::characterization {

struct StepInfo {
    int index = 0;            // 0-based among the procedure's steps
    int total = 0;
    std::string description;  // "pan 12 deg, tilt 0 deg", "true range 1.25 m", "sample glass"
};

class ProcedureObserver {
public:
    virtual ~ProcedureObserver() = default;
    virtual void stateChanged(ProcedureState /*state*/) {}
    virtual void stepStarted(const StepInfo & /*step*/) {}
    virtual void stepFinished(const StepInfo & /*step*/) {}
    // done of total steps finished (check excluded).
    virtual void progress(int /*done*/, int /*total*/) {}
    // Store this in the run's recording as an annotation (recordingtypes.h AnnotationRecord):
    // kind kAnnotationKind, the text, `seq` the first frame it refers to (-1 when none). The
    // annotations are what `analyse` rebuilds the report from (stepannotation.h).
    virtual void annotate(const std::string & /*text*/, std::int64_t /*seq*/) {}
    // The run stopped on an error (state Failed); the measured steps are kept.
    virtual void failed(const std::string & /*reason*/) {}
};

} // namespace radar::characterization
