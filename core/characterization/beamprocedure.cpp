#include "beamprocedure.h"

#include "beamanalysis.h"
#include "numbertext.h"
#include "reportjson.h"

#include <cmath>

namespace radar::characterization {
namespace {

constexpr double kPanTiltSpeedDegS = 60.0;   // the simulated PTU's pace (a real one is similar)
constexpr double kRequestOverheadS = 0.05;   // a command and its *OPC? round trip

// Node `index` as (tilt row, pan column): rows of constant tilt, pan back and forth
// (serpentine), so the PTU never swings back across a row.
std::pair<std::size_t, std::size_t> cell(int index, std::size_t pans)
{
    const std::size_t row = static_cast<std::size_t>(index) / pans;
    const std::size_t col = static_cast<std::size_t>(index) % pans;
    return {row, row % 2 == 1 ? pans - 1 - col : col};
}

} // namespace

BeamProcedure::BeamProcedure(Instrument &instrument, BeamParams params) : Procedure(instrument)
{
    m_run.params = std::move(params);
    m_pans = m_run.params.pan.values();
    m_tilts = m_run.params.tilt.values();
}

int BeamProcedure::stepCount() const
{
    return static_cast<int>(m_pans.size() * m_tilts.size());
}

double BeamProcedure::estimatedSeconds(double framePeriodS) const
{
    const double panStep = m_pans.size() > 1 ? std::abs(m_run.params.pan.step) : 0.0;
    const double rowMove = m_pans.size() > 1 ? 0.0 : std::abs(m_run.params.tilt.step);
    const double perNode = (m_run.params.perNode + 1) * framePeriodS + (panStep + rowMove) / kPanTiltSpeedDegS + kRequestOverheadS;
    return stepCount() * perNode + m_run.params.perNode * framePeriodS;
}

nlohmann::json BeamProcedure::reportJson(const std::string &recordingPath) const
{
    return characterization::reportJson(AnyRun(m_run), recordingPath);
}

std::string BeamProcedure::csv() const
{
    return reportCsv(AnyRun(m_run));
}

BeamReport BeamProcedure::report() const
{
    return analyseBeam(m_run);
}

bool BeamProcedure::checkInfo(const InstrumentInfo &info, std::string &)
{
    m_run.context = {info.idn, info.configJson, info.config};
    return true;
}

bool BeamProcedure::checkCollected(const std::vector<Frame> &frames, std::string &reason)
{
    double rangeM = 0;
    if (!findReflector(frames, geometryOf(m_run.context.config), rangeM, reason))
        return false;
    m_run.checkFrames = frames;
    for (Frame &f : m_run.checkFrames)
        f.ifCodes.clear();
    return true;
}

void BeamProcedure::planStep(int index, std::vector<Request> &moves)
{
    const auto [row, col] = cell(index, m_pans.size());
    Request r;
    r.panDeg = m_pans[col];
    r.tiltDeg = m_tilts[row];
    if (info().hasPanTilt) {
        r.kind = Request::Kind::MovePanTilt;
    } else {
        r.kind = Request::Kind::HandStep;
        r.instruction = "Turn the sensor to pan " + shortestText(r.panDeg) + " deg, tilt " + shortestText(r.tiltDeg) +
                        " deg, the reflector staying where it is";
    }
    moves.push_back(r);
}

std::string BeamProcedure::describeStep(int index) const
{
    const auto [row, col] = cell(index, m_pans.size());
    return "pan " + shortestText(m_pans[col]) + " deg, tilt " + shortestText(m_tilts[row]) + " deg";
}

std::string BeamProcedure::stepCollected(int index, std::vector<Frame> frames)
{
    const auto [row, col] = cell(index, m_pans.size());
    BeamRun::Node node;
    node.panDeg = m_pans[col];
    node.tiltDeg = m_tilts[row];
    node.frames = std::move(frames);
    for (Frame &f : node.frames)
        f.ifCodes.clear();
    m_run.nodes.push_back(std::move(node));
    return stepAnnotation(index, m_run.nodes.back());
}

std::string BeamProcedure::runAnnotation() const
{
    return characterization::runAnnotation(m_run.params);
}

} // namespace radar::characterization
