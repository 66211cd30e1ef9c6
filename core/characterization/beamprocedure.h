#pragma once
// Beam pattern (thesis 6.1.1): the PTU scans a pan x tilt mesh (or one cross-section) around a
// corner reflector; N frames per node averaged in power. The check collects N frames where the
// sensor points at the start and takes the strongest target in the band as the reflector; each
// node's level is then the strongest bin inside a range gate around it. Without a pan-tilt
// unit every node is a hand step.

#include "procedure.h"
#include "procedureparams.h"
#include "reports.h"
#include "stepannotation.h"

namespace radar::characterization {

class BeamProcedure : public Procedure {
public:
    BeamProcedure(Instrument &instrument, BeamParams params);

    int stepCount() const override;
    double estimatedSeconds(double framePeriodS) const override;
    const char *name() const override { return "beam"; }
    nlohmann::json reportJson(const std::string &recordingPath) const override;
    std::string csv() const override;

    BeamReport report() const;           // of the nodes measured so far
    const BeamRun &run() const { return m_run; }

protected:
    bool checkInfo(const InstrumentInfo &info, std::string &reason) override;
    int checkFrames() const override { return m_run.params.perNode; }
    bool checkCollected(const std::vector<Frame> &frames, std::string &reason) override;
    void planStep(int index, std::vector<Request> &moves) override;
    int framesPerStep() const override { return m_run.params.perNode; }
    std::string describeStep(int index) const override;
    std::string stepCollected(int index, std::vector<Frame> frames) override;
    std::string runAnnotation() const override;

private:
    std::vector<double> m_pans, m_tilts;
    BeamRun m_run;
};

} // namespace radar::characterization
