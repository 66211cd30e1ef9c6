#pragma once
// Visibility (thesis 6.2.2): a flat surface seen from a range of incidence angles, the sensor
// always aimed at one spot `distance` away. With autoHandSteps on the simulator the spot is
// `distance` along the starting boresight and the sensor is placed on the circle around it by
// SIMulation:SENSor (angle 0 = where it started, positive counter-clockwise seen from above);
// otherwise each angle is a hand step.

#include "procedure.h"
#include "procedureparams.h"
#include "reports.h"
#include "stepannotation.h"

namespace radar::characterization {

class VisibilityProcedure : public Procedure {
public:
    VisibilityProcedure(Instrument &instrument, VisibilityParams params);

    int stepCount() const override;
    double estimatedSeconds(double framePeriodS) const override;
    const char *name() const override { return "visibility"; }
    nlohmann::json reportJson(const std::string &recordingPath) const override;
    std::string csv() const override;

    VisibilityReport report() const;
    const VisibilityRun &run() const { return m_run; }

protected:
    bool checkInfo(const InstrumentInfo &info, std::string &reason) override;
    void planStep(int index, std::vector<Request> &moves) override;
    int framesPerStep() const override { return m_run.params.perAngle; }
    std::string describeStep(int index) const override;
    std::string stepCollected(int index, std::vector<Frame> frames) override;
    std::string runAnnotation() const override;

private:
    std::vector<double> m_angles;
    bool m_place = false;
    double m_spotX = 0, m_spotY = 0, m_z = 0, m_headingDeg = 0;
    VisibilityRun m_run;
};

} // namespace radar::characterization
