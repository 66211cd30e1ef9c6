#include "rangeprocedure.h"

#include "numbertext.h"
#include "rangeanalysis.h"
#include "reportjson.h"

#include <cmath>
#include <limits>

namespace radar::characterization {
namespace {

constexpr double kStageSpeedMS = 0.25;      // the simulated stage's pace
constexpr double kRequestOverheadS = 0.05;
constexpr double kPi = 3.14159265358979323846;

} // namespace

RangeProcedure::RangeProcedure(Instrument &instrument, RangeParams params) : Procedure(instrument)
{
    m_run.params = std::move(params);
    m_trueRanges = m_run.params.trueRange.values();
    m_typed.assign(m_trueRanges.size(), std::numeric_limits<double>::quiet_NaN());
}

int RangeProcedure::stepCount() const
{
    return static_cast<int>(m_trueRanges.size());
}

double RangeProcedure::estimatedSeconds(double framePeriodS) const
{
    const double move = std::abs(m_run.params.trueRange.step) / kStageSpeedMS;
    return stepCount() * ((m_run.params.perStep + 1) * framePeriodS + move + kRequestOverheadS);
}

nlohmann::json RangeProcedure::reportJson(const std::string &recordingPath) const
{
    return characterization::reportJson(AnyRun(m_run), recordingPath);
}

std::string RangeProcedure::csv() const
{
    return reportCsv(AnyRun(m_run));
}

RangeReport RangeProcedure::report() const
{
    return analyseRange(m_run);
}

bool RangeProcedure::checkInfo(const InstrumentInfo &info, std::string &)
{
    m_run.context = {info.idn, info.configJson, info.config};
    m_useStage = info.hasStage;
    return true;
}

// The sensor moves forward (towards the target) by target distance - true range: the stage's
// offset on top of where a placement last put the sensor along the starting boresight.
void RangeProcedure::planStep(int index, std::vector<Request> &moves)
{
    const double forward = m_run.params.targetDistanceM - m_trueRanges[static_cast<std::size_t>(index)];
    const double stage = forward - m_placedM;
    const InstrumentInfo &i = info();
    const bool travelKnown = i.stageMaxM > i.stageMinM;
    if (m_useStage && (!travelKnown || (stage >= i.stageMinM && stage <= i.stageMaxM))) {
        Request r;
        r.kind = Request::Kind::MoveStage;
        r.stageM = stage;
        moves.push_back(r);
        m_stageM = stage;
        return;
    }
    planPlacement(index, moves);
}

bool RangeProcedure::replan(int index, const Request &refused, std::vector<Request> &moves)
{
    if (refused.kind != Request::Kind::MoveStage)
        return false;
    moves.clear();
    m_stageM = m_lastStageM; // the refused move left the stage where it was
    planPlacement(index, moves);
    return true;
}

void RangeProcedure::planPlacement(int index, std::vector<Request> &moves)
{
    const InstrumentInfo &i = info();
    const double trueM = m_trueRanges[static_cast<std::size_t>(index)];
    if (i.autoHandSteps && i.isSimulator && i.startPose.known()) {
        // Along the starting boresight, less what the stage adds on top.
        const double along = m_run.params.targetDistanceM - trueM - m_stageM;
        const double h = i.startPose.headingDeg * kPi / 180.0;
        Request r;
        r.kind = Request::Kind::PlaceSensor;
        r.x = i.startPose.x + along * std::cos(h);
        r.y = i.startPose.y + along * std::sin(h);
        r.z = std::isfinite(i.startPose.z) ? i.startPose.z : 1.3;
        r.headingDeg = i.startPose.headingDeg;
        moves.push_back(r);
        m_placedM = along;
        return;
    }
    planHand(index, moves);
}

void RangeProcedure::planHand(int index, std::vector<Request> &moves) const
{
    const double trueM = m_trueRanges[static_cast<std::size_t>(index)];
    Request r;
    r.kind = Request::Kind::HandStep;
    r.instruction = "Move the sensor along its boresight until the target is " + fixedText(trueM, 3) + " m away";
    r.valuePrompt = "the true distance in metres, if not " + fixedText(trueM, 3);
    moves.push_back(r);
}

void RangeProcedure::handValue(int index, double value)
{
    if (std::isfinite(value) && value > 0)
        m_typed[static_cast<std::size_t>(index)] = value;
}

std::string RangeProcedure::describeStep(int index) const
{
    return "true range " + fixedText(m_trueRanges[static_cast<std::size_t>(index)], 3) + " m";
}

std::string RangeProcedure::stepCollected(int index, std::vector<Frame> frames)
{
    RangeRun::Step s;
    const auto i = static_cast<std::size_t>(index);
    s.trueM = std::isfinite(m_typed[i]) ? m_typed[i] : m_trueRanges[i];
    s.frames = std::move(frames);
    for (Frame &f : s.frames)
        f.ifCodes.clear();
    m_lastStageM = m_stageM;
    m_run.steps.push_back(std::move(s));
    return stepAnnotation(index, m_run.steps.back());
}

std::string RangeProcedure::runAnnotation() const
{
    return characterization::runAnnotation(m_run.params);
}

} // namespace radar::characterization
