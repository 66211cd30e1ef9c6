#include "visibilityprocedure.h"

#include "numbertext.h"
#include "reportjson.h"
#include "visibilityanalysis.h"

#include <cmath>

namespace radar::characterization {
namespace {

constexpr double kPlacementS = 0.05;
constexpr double kPi = 3.14159265358979323846;

} // namespace

VisibilityProcedure::VisibilityProcedure(Instrument &instrument, VisibilityParams params) : Procedure(instrument)
{
    m_run.params = std::move(params);
    m_angles = m_run.params.angles.values();
}

int VisibilityProcedure::stepCount() const
{
    return static_cast<int>(m_angles.size());
}

double VisibilityProcedure::estimatedSeconds(double framePeriodS) const
{
    return stepCount() * ((m_run.params.perAngle + 1) * framePeriodS + kPlacementS);
}

nlohmann::json VisibilityProcedure::reportJson(const std::string &recordingPath) const
{
    return characterization::reportJson(AnyRun(m_run), recordingPath);
}

std::string VisibilityProcedure::csv() const
{
    return reportCsv(AnyRun(m_run));
}

VisibilityReport VisibilityProcedure::report() const
{
    return analyseVisibility(m_run);
}

bool VisibilityProcedure::checkInfo(const InstrumentInfo &info, std::string &)
{
    m_run.context = {info.idn, info.configJson, info.config};
    m_place = info.autoHandSteps && info.isSimulator && info.startPose.known();
    if (m_place) {
        m_headingDeg = info.startPose.headingDeg;
        const double h = m_headingDeg * kPi / 180.0;
        m_spotX = info.startPose.x + m_run.params.distanceM * std::cos(h);
        m_spotY = info.startPose.y + m_run.params.distanceM * std::sin(h);
        m_z = std::isfinite(info.startPose.z) ? info.startPose.z : 1.3;
    }
    return true;
}

void VisibilityProcedure::planStep(int index, std::vector<Request> &moves)
{
    const double angle = m_angles[static_cast<std::size_t>(index)];
    Request r;
    if (m_place) {
        // On the circle around the spot, facing it: the boresight turned by `angle`.
        const double h = (m_headingDeg + angle) * kPi / 180.0;
        r.kind = Request::Kind::PlaceSensor;
        r.x = m_spotX - m_run.params.distanceM * std::cos(h);
        r.y = m_spotY - m_run.params.distanceM * std::sin(h);
        r.z = m_z;
        r.headingDeg = m_headingDeg + angle;
    } else {
        r.kind = Request::Kind::HandStep;
        r.instruction = "Place the sensor " + shortestText(m_run.params.distanceM) + " m from the spot on the " +
                        (m_run.params.material.empty() ? std::string("surface") : m_run.params.material) + ", at " +
                        shortestText(angle) + " deg from where it started, aimed at the spot";
    }
    moves.push_back(r);
}

std::string VisibilityProcedure::describeStep(int index) const
{
    return "angle " + shortestText(m_angles[static_cast<std::size_t>(index)]) + " deg";
}

std::string VisibilityProcedure::stepCollected(int index, std::vector<Frame> frames)
{
    VisibilityRun::Step s;
    s.angleDeg = m_angles[static_cast<std::size_t>(index)];
    s.frames = std::move(frames);
    for (Frame &f : s.frames)
        f.ifCodes.clear();
    m_run.steps.push_back(std::move(s));
    return stepAnnotation(index, m_run.steps.back());
}

std::string VisibilityProcedure::runAnnotation() const
{
    return characterization::runAnnotation(m_run.params);
}

} // namespace radar::characterization
