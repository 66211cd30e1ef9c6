#include "reportjson.h"

#include "beamanalysis.h"
#include "jsonparse.h"
#include "materialsanalysis.h"
#include "numbertext.h"
#include "rangeanalysis.h"
#include "visibilityanalysis.h"

#include <cmath>
#include <sstream>

namespace radar::characterization {
namespace {

using nlohmann::json;

// NaN and infinities are not JSON: a value that could not be determined is null.
json number(double v)
{
    return std::isfinite(v) ? json(v) : json(nullptr);
}

json crossSection(const std::optional<CrossSection> &c)
{
    if (!c)
        return nullptr;
    json lobes = json::array();
    for (const Sidelobe &s : c->sidelobes)
        lobes.push_back({{"angle_deg", number(s.angleDeg)}, {"level_db", number(s.levelDb)}});
    json j = {{"width_deg", number(c->widthDeg)}, {"peak_deg", number(c->peakDeg)}, {"sidelobes", lobes}};
    if (c->fit.ok)
        j["gaussian_fit"] = {{"width_deg", number(c->fit.widthDeg)},
                             {"width_std_deg", number(c->fit.widthStdDeg)},
                             {"centre_deg", number(c->fit.centreDeg)},
                             {"peak_db", number(c->fit.peakDb)}};
    else
        j["gaussian_fit"] = nullptr;
    return j;
}

json stats(const ErrorStats &s)
{
    return {{"mean_m", number(s.meanM)}, {"std_m", number(s.stdM)}, {"rms_m", number(s.rmsM)}, {"n", s.n}};
}

json histogramJson(const Histogram &h)
{
    return {{"from_m", number(h.fromM)}, {"bin_width_m", number(h.binWidthM)}, {"counts", h.counts}};
}

json numbers(const std::vector<double> &v)
{
    json a = json::array();
    for (double x : v)
        a.push_back(number(x));
    return a;
}

const RunContext &contextOf(const AnyRun &run)
{
    return std::visit([](const auto &r) -> const RunContext & { return r.context; }, run);
}

const char *procedureOf(const AnyRun &run)
{
    static const char *names[] = {"beam", "range", "materials", "visibility"};
    return names[run.index()];
}

} // namespace

json toJson(const BeamReport &r)
{
    json nodes = json::array();
    for (const BeamNode &n : r.nodes)
        nodes.push_back({{"pan_deg", number(n.panDeg)}, {"tilt_deg", number(n.tiltDeg)}, {"level_db", number(n.levelDb)}});
    return {{"nodes", nodes},
            {"horizontal", crossSection(r.horizontal)},
            {"vertical", crossSection(r.vertical)},
            {"reflector_m", number(r.reflectorM)},
            {"gate_m", json::array({number(r.gateFromM), number(r.gateToM)})}};
}

json toJson(const RangeReport &r)
{
    json steps = json::array();
    for (const RangeStepResult &s : r.steps)
        steps.push_back({{"true_m", number(s.trueM)}, {"measured_m", numbers(s.measuredM)}, {"refined_m", numbers(s.refinedM)}});
    json fit = {{"scale", number(r.fit.scale)}, {"offset_m", number(r.fit.offsetM)}, {"scale_std", number(r.fit.scaleStd)},
                {"offset_std_m", number(r.fit.offsetStdM)}, {"n", r.fit.n}};
    return {{"steps", steps},
            {"min_valid_m", number(r.minValidM)},
            {"bin_m", number(r.binM)},
            {"error", stats(r.error)},
            {"refined_error", stats(r.refinedError)},
            {"histogram", histogramJson(r.histogram)},
            {"refined_histogram", histogramJson(r.refinedHistogram)},
            {"fit", r.fit.ok ? fit : json(nullptr)}};
}

json toJson(const MaterialsReport &r)
{
    json samples = json::array();
    for (const MaterialResult &m : r.samples) {
        json s = {{"name", m.name}, {"transmittance_db", number(m.transmittanceDb)}, {"reflectivity_db", number(m.reflectivityDb)}};
        if (const ThesisMaterial *t = thesisMaterial(m.name)) // thesis Table 6.1's value beside it
            s["thesis"] = {{"transmittance_db", t->transmittanceDb}, {"reflectivity_db", t->reflectivityDb}};
        samples.push_back(std::move(s));
    }
    return {{"reference_db", number(r.referenceDb)},
            {"air_reflectivity_db", number(r.airReflectivityDb)},
            {"reflector_m", number(r.reflectorM)},
            {"sample_m", number(r.sampleM)},
            {"samples", samples}};
}

json toJson(const VisibilityReport &r)
{
    json angles = json::array();
    for (const AngleLevel &a : r.angles)
        angles.push_back({{"angle_deg", number(a.angleDeg)}, {"level_db", number(a.levelDb)}});
    return {{"material", r.material},
            {"distance_m", number(r.distanceM)},
            {"angles", angles},
            {"visibility_deg", number(r.visibilityDeg)},
            {"visibility_raw_deg", number(r.rawVisibilityDeg)},
            {"centre_deg", number(r.centreDeg)},
            {"diffuse_db", number(r.diffuseDb)}};
}

json reportJson(const AnyRun &run, const std::string &recordingPath)
{
    json body = std::visit(
        [](const auto &r) -> json {
            using T = std::decay_t<decltype(r)>;
            if constexpr (std::is_same_v<T, BeamRun>)
                return toJson(analyseBeam(r));
            else if constexpr (std::is_same_v<T, RangeRun>)
                return toJson(analyseRange(r));
            else if constexpr (std::is_same_v<T, MaterialsRun>)
                return toJson(analyseMaterials(r));
            else
                return toJson(analyseVisibility(r));
        },
        run);
    const RunContext &c = contextOf(run);
    json config;
    std::string error;
    if (!parseJson(c.configJson, config, error))
        config = nullptr; // the configuration's text was not JSON: say so rather than invent one
    json report = {{"procedure", procedureOf(run)}, {"server", c.idn}, {"config", config}, {"recording", recordingPath}};
    for (auto &[key, value] : body.items())
        report[key] = value;
    return report;
}

namespace {

// One CSV line per frame: the step, its position, the frame's seq, and what the analysis reads.
void frameLines(std::ostringstream &out, int step, const std::string &position, const std::vector<Frame> &frames,
                const std::vector<std::string> &values)
{
    for (std::size_t i = 0; i < frames.size(); ++i)
        out << step << ',' << position << ',' << frames[i].seq << ',' << (i < values.size() ? values[i] : "") << '\n';
}

std::string rangeCsv(const RangeRun &run)
{
    const RangeReport rep = analyseRange(run);
    std::ostringstream out;
    out << "step,true_m,seq,measured_m,refined_m\n";
    for (std::size_t s = 0; s < run.steps.size(); ++s) {
        const RangeStepResult &r = rep.steps[s];
        for (std::size_t i = 0; i < r.measuredM.size(); ++i)
            out << s << ',' << shortestText(r.trueM) << ',' << r.seqs[i] << ',' << shortestText(r.measuredM[i]) << ','
                << shortestText(r.refinedM[i]) << '\n';
    }
    return out.str();
}

// Per frame, the level the analysis reads from the step's frames, each alone.
template <typename Level>
std::vector<std::string> perFrame(const std::vector<Frame> &frames, Level level)
{
    std::vector<std::string> v;
    for (const Frame &f : frames)
        v.push_back(fixedText(level(std::vector<Frame>{f}), 3));
    return v;
}

} // namespace

std::string reportCsv(const AnyRun &run)
{
    std::ostringstream out;
    if (const auto *b = std::get_if<BeamRun>(&run)) {
        const BeamReport rep = analyseBeam(*b);
        const SpectrumGeometry g = geometryOf(b->context.config);
        out << "step,pan_deg,tilt_deg,seq,gated_level_db\n";
        for (std::size_t i = 0; i < b->nodes.size(); ++i) {
            const auto &n = b->nodes[i];
            frameLines(out, static_cast<int>(i), shortestText(n.panDeg) + ',' + shortestText(n.tiltDeg), n.frames,
                       perFrame(n.frames, [&](const std::vector<Frame> &f) { return gatedLevelDb(f, g, rep.gateFromM, rep.gateToM); }));
        }
    } else if (const auto *r = std::get_if<RangeRun>(&run)) {
        return rangeCsv(*r);
    } else if (const auto *m = std::get_if<MaterialsRun>(&run)) {
        const MaterialsReport rep = analyseMaterials(*m);
        out << "step,sample,seq,reflector_bin_db,sample_bin_db\n";
        for (std::size_t i = 0; i < m->steps.size(); ++i) {
            const auto &s = m->steps[i];
            for (const Frame &f : s.frames) {
                auto level = [&](int bin) {
                    return bin < static_cast<int>(f.spectrumDb.size()) ? fixedText(f.spectrumDb[static_cast<std::size_t>(bin)], 3) : std::string();
                };
                out << i << ',' << s.sample << ',' << f.seq << ',' << level(rep.reflectorBin) << ',' << level(rep.sampleBin) << '\n';
            }
        }
    } else if (const auto *v = std::get_if<VisibilityRun>(&run)) {
        const SpectrumGeometry g = geometryOf(v->context.config);
        out << "step,angle_deg,seq,echo_db\n";
        for (std::size_t i = 0; i < v->steps.size(); ++i) {
            const auto &s = v->steps[i];
            frameLines(out, static_cast<int>(i), shortestText(s.angleDeg), s.frames,
                       perFrame(s.frames, [&](const std::vector<Frame> &f) { return surfaceEchoDb(f, g, v->params.distanceM); }));
        }
    }
    return out.str();
}

} // namespace radar::characterization
