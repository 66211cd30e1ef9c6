#pragma once
// Range accuracy (thesis 6.1.2): the target stays, the sensor moves along its boresight so the
// true range goes from..to; N frames per step. Moves by STAGe:POSition where its travel allows
// (true = target distance - stage position), else with autoHandSteps by SIMulation:SENSor along
// the starting boresight, else by hand (the person may type the true distance).

#include "procedure.h"
#include "procedureparams.h"
#include "reports.h"
#include "stepannotation.h"

namespace radar::characterization {

class RangeProcedure : public Procedure {
public:
    RangeProcedure(Instrument &instrument, RangeParams params);

    int stepCount() const override;
    double estimatedSeconds(double framePeriodS) const override;
    const char *name() const override { return "range"; }
    nlohmann::json reportJson(const std::string &recordingPath) const override;
    std::string csv() const override;

    RangeReport report() const;
    const RangeRun &run() const { return m_run; }

protected:
    bool checkInfo(const InstrumentInfo &info, std::string &reason) override;
    void planStep(int index, std::vector<Request> &moves) override;
    bool replan(int index, const Request &refused, std::vector<Request> &moves) override;
    void handValue(int index, double value) override;
    int framesPerStep() const override { return m_run.params.perStep; }
    std::string describeStep(int index) const override;
    std::string stepCollected(int index, std::vector<Frame> frames) override;
    std::string runAnnotation() const override;

private:
    void planPlacement(int index, std::vector<Request> &moves);
    void planHand(int index, std::vector<Request> &moves) const;

    std::vector<double> m_trueRanges;
    std::vector<double> m_typed;   // NaN unless the hand step's answer gave a number
    bool m_useStage = false;
    double m_stageM = 0;      // where the stage is (or goes) for the step being planned
    double m_lastStageM = 0;  // where it was at the last measured step
    double m_placedM = 0;     // where SIMulation:SENSor put the sensor along the starting boresight
    RangeRun m_run;
};

} // namespace radar::characterization
