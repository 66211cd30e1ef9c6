#include "stepannotation.h"

#include "jsonparse.h"
#include "radarconfig.h"

#include <nlohmann/json.hpp>

namespace radar::characterization {
namespace {

using nlohmann::json;

json sweepJson(const Sweep &s)
{
    return json::array({s.from, s.to, s.step});
}

json seqsOf(const std::vector<Frame> &frames)
{
    json seqs = json::array();
    for (const Frame &f : frames)
        seqs.push_back(f.seq);
    return seqs;
}

json head(const char *procedure)
{
    json j = json::object();
    j["characterize"] = procedure;
    return j;
}

json stepHead(const char *procedure, int index, const std::vector<Frame> &frames)
{
    json j = head(procedure);
    j["step"] = index;
    j["seqs"] = seqsOf(frames);
    return j;
}

} // namespace

std::string runAnnotation(const BeamParams &p)
{
    json j = head("beam");
    j["format"] = 1;
    j["params"] = {{"pan", sweepJson(p.pan)}, {"tilt", sweepJson(p.tilt)}, {"per_node", p.perNode}};
    return j.dump();
}

std::string runAnnotation(const RangeParams &p)
{
    json j = head("range");
    j["format"] = 1;
    j["params"] = {{"target_distance_m", p.targetDistanceM},
                   {"true_m", sweepJson(p.trueRange)},
                   {"per_step", p.perStep},
                   {"detector", std::string(toString(p.detector))}};
    return j.dump();
}

std::string runAnnotation(const MaterialsParams &p)
{
    json j = head("materials");
    j["format"] = 1;
    j["params"] = {{"samples", p.samples},
                   {"per_sample", p.perSample},
                   {"reflector_m", p.reflectorM},
                   {"sample_m", p.sampleM}};
    return j.dump();
}

std::string runAnnotation(const VisibilityParams &p)
{
    json j = head("visibility");
    j["format"] = 1;
    j["params"] = {{"material", p.material},
                   {"angles", sweepJson(p.angles)},
                   {"distance_m", p.distanceM},
                   {"per_angle", p.perAngle}};
    return j.dump();
}

std::string checkAnnotation(const char *procedure, const std::vector<Frame> &frames)
{
    json j = head(procedure);
    j["step"] = "check";
    j["seqs"] = seqsOf(frames);
    return j.dump();
}

std::string stepAnnotation(int index, const BeamRun::Node &node)
{
    json j = stepHead("beam", index, node.frames);
    j["pan_deg"] = node.panDeg;
    j["tilt_deg"] = node.tiltDeg;
    return j.dump();
}

std::string stepAnnotation(int index, const RangeRun::Step &step)
{
    json j = stepHead("range", index, step.frames);
    j["true_m"] = step.trueM;
    return j.dump();
}

std::string stepAnnotation(int index, const MaterialsRun::Step &step)
{
    json j = stepHead("materials", index, step.frames);
    j["sample"] = step.sample;
    return j.dump();
}

std::string stepAnnotation(int index, const VisibilityRun::Step &step)
{
    json j = stepHead("visibility", index, step.frames);
    j["angle_deg"] = step.angleDeg;
    return j.dump();
}

namespace {

// Reads what the writers above wrote; anything else is an error naming the key.
class Reader {
public:
    Reader(const RunContext &context, const FrameLookup &frames) : m_context(context), m_frames(frames) {}

    bool read(const std::vector<std::string> &texts, AnyRun &out, std::string &error)
    {
        for (std::size_t i = 0; i < texts.size(); ++i) {
            json j;
            std::string parseError;
            if (!parseJson(texts[i], j, parseError) || !j.is_object() || !j.contains("characterize"))
                continue; // an annotation of someone else (a note)
            m_where = "annotation " + std::to_string(i + 1);
            if (!take(j, error))
                return false;
        }
        if (!m_run) {
            error = "the recording holds no characterization run (no \"characterize\" annotation with \"params\")";
            return false;
        }
        out = std::move(*m_run);
        return true;
    }

private:
    bool fail(std::string &error, const std::string &what) const
    {
        error = m_where + " of the characterization: " + what;
        return false;
    }

    template <typename T>
    bool get(const json &j, const char *key, T &out, std::string &error) const
    {
        if (!j.contains(key))
            return fail(error, std::string("\"") + key + "\" is missing");
        try {
            out = j.at(key).get<T>();
        } catch (const std::exception &) {
            return fail(error, std::string("\"") + key + "\" has the wrong type");
        }
        return true;
    }

    bool sweep(const json &p, const char *key, Sweep &out, std::string &error) const
    {
        std::vector<double> v;
        if (!get(p, key, v, error))
            return false;
        if (v.size() != 3)
            return fail(error, std::string("\"") + key + "\" must be [from, to, step]");
        out = {v[0], v[1], v[2]};
        return true;
    }

    bool frames(const json &j, std::vector<Frame> &out, std::string &error) const
    {
        std::vector<std::uint64_t> seqs;
        if (!get(j, "seqs", seqs, error))
            return false;
        for (std::uint64_t s : seqs) {
            Frame f;
            if (!m_frames(s, f))
                return fail(error, "frame seq " + std::to_string(s) + " is not in the recording");
            out.push_back(std::move(f));
        }
        return true;
    }

    bool take(const json &j, std::string &error)
    {
        std::string procedure;
        if (!get(j, "characterize", procedure, error))
            return false;
        if (j.contains("params"))
            return params(procedure, j.at("params"), error);
        if (!m_run)
            return fail(error, "a step comes before the run's parameters");
        if (j.contains("step") && j.at("step").is_string()) {
            auto *beam = std::get_if<BeamRun>(&*m_run);
            if (!beam)
                return fail(error, "only the beam procedure has a check step");
            beam->checkFrames.clear();
            return frames(j, beam->checkFrames, error);
        }
        return step(j, error);
    }

    bool params(const std::string &procedure, const json &p, std::string &error)
    {
        if (!p.is_object())
            return fail(error, "\"params\" must be an object");
        if (procedure == "beam") {
            BeamRun r;
            r.context = m_context;
            if (!sweep(p, "pan", r.params.pan, error) || !sweep(p, "tilt", r.params.tilt, error) ||
                !get(p, "per_node", r.params.perNode, error))
                return false;
            m_run = std::move(r);
        } else if (procedure == "range") {
            RangeRun r;
            r.context = m_context;
            std::string detector;
            if (!get(p, "target_distance_m", r.params.targetDistanceM, error) || !sweep(p, "true_m", r.params.trueRange, error) ||
                !get(p, "per_step", r.params.perStep, error) || !get(p, "detector", detector, error))
                return false;
            const auto mode = parseDetectorMode(detector);
            if (!mode)
                return fail(error, "\"detector\" must be MAX, THRESHOLD or CFAR, not \"" + detector + "\"");
            r.params.detector = *mode;
            m_run = std::move(r);
        } else if (procedure == "materials") {
            MaterialsRun r;
            r.context = m_context;
            if (!get(p, "samples", r.params.samples, error) || !get(p, "per_sample", r.params.perSample, error) ||
                !get(p, "reflector_m", r.params.reflectorM, error) || !get(p, "sample_m", r.params.sampleM, error))
                return false;
            m_run = std::move(r);
        } else if (procedure == "visibility") {
            VisibilityRun r;
            r.context = m_context;
            if (!get(p, "material", r.params.material, error) || !sweep(p, "angles", r.params.angles, error) ||
                !get(p, "distance_m", r.params.distanceM, error) || !get(p, "per_angle", r.params.perAngle, error))
                return false;
            m_run = std::move(r);
        } else {
            return fail(error, "unknown procedure \"" + procedure + "\" (beam, range, materials or visibility)");
        }
        return true;
    }

    bool step(const json &j, std::string &error)
    {
        if (auto *r = std::get_if<BeamRun>(&*m_run)) {
            BeamRun::Node n;
            if (!get(j, "pan_deg", n.panDeg, error) || !get(j, "tilt_deg", n.tiltDeg, error) || !frames(j, n.frames, error))
                return false;
            r->nodes.push_back(std::move(n));
        } else if (auto *r = std::get_if<RangeRun>(&*m_run)) {
            RangeRun::Step s;
            if (!get(j, "true_m", s.trueM, error) || !frames(j, s.frames, error))
                return false;
            r->steps.push_back(std::move(s));
        } else if (auto *r = std::get_if<MaterialsRun>(&*m_run)) {
            MaterialsRun::Step s;
            if (!get(j, "sample", s.sample, error) || !frames(j, s.frames, error))
                return false;
            r->steps.push_back(std::move(s));
        } else if (auto *r = std::get_if<VisibilityRun>(&*m_run)) {
            VisibilityRun::Step s;
            if (!get(j, "angle_deg", s.angleDeg, error) || !frames(j, s.frames, error))
                return false;
            r->steps.push_back(std::move(s));
        }
        return true;
    }

    const RunContext &m_context;
    const FrameLookup &m_frames;
    std::optional<AnyRun> m_run;
    std::string m_where;
};

} // namespace

bool rebuildRun(const std::vector<std::string> &annotations, const RunContext &context, const FrameLookup &frames,
                AnyRun &out, std::string &error)
{
    return Reader(context, frames).read(annotations, out, error);
}

} // namespace radar::characterization
