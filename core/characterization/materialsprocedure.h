#pragma once
// Materials (thesis 6.2.1): a corner reflector 5 m ahead, the reference without a sample
// ("air") first, then each sample across the beam at 3 m; N frames each. Samples are placed by
// SIMulation:SAMPle with autoHandSteps, else by hand.

#include "procedure.h"
#include "procedureparams.h"
#include "reports.h"
#include "stepannotation.h"

namespace radar::characterization {

class MaterialsProcedure : public Procedure {
public:
    MaterialsProcedure(Instrument &instrument, MaterialsParams params);

    int stepCount() const override;
    double estimatedSeconds(double framePeriodS) const override;
    const char *name() const override { return "materials"; }
    nlohmann::json reportJson(const std::string &recordingPath) const override;
    std::string csv() const override;

    MaterialsReport report() const;
    const MaterialsRun &run() const { return m_run; }

protected:
    void planStep(int index, std::vector<Request> &moves) override;
    int framesPerStep() const override { return m_run.params.perSample; }
    std::string describeStep(int index) const override;
    std::string stepCollected(int index, std::vector<Frame> frames) override;
    std::string runAnnotation() const override;

private:
    std::string sampleOf(int index) const;  // "air" for step 0
    MaterialsRun m_run;
};

} // namespace radar::characterization
