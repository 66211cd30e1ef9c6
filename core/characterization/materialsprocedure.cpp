#include "materialsprocedure.h"

#include "materialsanalysis.h"
#include "numbertext.h"
#include "reportjson.h"

namespace radar::characterization {
namespace {

constexpr double kSampleChangeS = 0.1;  // SIMulation:SAMPle and its round trip

} // namespace

MaterialsProcedure::MaterialsProcedure(Instrument &instrument, MaterialsParams params) : Procedure(instrument)
{
    m_run.params = std::move(params);
}

int MaterialsProcedure::stepCount() const
{
    return static_cast<int>(m_run.params.samples.size()) + 1;
}

double MaterialsProcedure::estimatedSeconds(double framePeriodS) const
{
    return stepCount() * ((m_run.params.perSample + 1) * framePeriodS + kSampleChangeS);
}

nlohmann::json MaterialsProcedure::reportJson(const std::string &recordingPath) const
{
    return characterization::reportJson(AnyRun(m_run), recordingPath);
}

std::string MaterialsProcedure::csv() const
{
    return reportCsv(AnyRun(m_run));
}

MaterialsReport MaterialsProcedure::report() const
{
    return analyseMaterials(m_run);
}

std::string MaterialsProcedure::sampleOf(int index) const
{
    return index == 0 ? "air" : m_run.params.samples[static_cast<std::size_t>(index - 1)];
}

void MaterialsProcedure::planStep(int index, std::vector<Request> &moves)
{
    if (index == 0)
        m_run.context = {info().idn, info().configJson, info().config};
    Request r;
    if (info().autoHandSteps && info().isSimulator) {
        r.kind = Request::Kind::SetSample;
        r.sample = index == 0 ? "NONE" : sampleOf(index);
    } else {
        r.kind = Request::Kind::HandStep;
        const std::string reflector = shortestText(m_run.params.reflectorM), sample = shortestText(m_run.params.sampleM);
        r.instruction = index == 0 ? "Take every sample out of the beam; the corner reflector stays " + reflector + " m ahead"
                                   : "Put the " + sampleOf(index) + " sample across the whole beam " + sample +
                                         " m from the sensor, the reflector staying " + reflector + " m ahead";
    }
    moves.push_back(r);
}

std::string MaterialsProcedure::describeStep(int index) const
{
    return index == 0 ? "reference without a sample (air)" : "sample " + sampleOf(index);
}

std::string MaterialsProcedure::stepCollected(int index, std::vector<Frame> frames)
{
    MaterialsRun::Step s;
    s.sample = sampleOf(index);
    s.frames = std::move(frames);
    for (Frame &f : s.frames)
        f.ifCodes.clear();
    m_run.steps.push_back(std::move(s));
    return stepAnnotation(index, m_run.steps.back());
}

std::string MaterialsProcedure::runAnnotation() const
{
    return characterization::runAnnotation(m_run.params);
}

} // namespace radar::characterization
