#pragma once
// What a run measured, as the procedures keep it and as a recording gives it back, and the text
// of the annotations that mark it in the recording. The report is a pure function of a run
// (analyse*() in the *analysis.h files, reportjson.h), so the live run and `analyse` on its
// recording give the same report, exactly, from the same frames.
//
// Annotations (recordingtypes.h AnnotationRecord, kind kAnnotationKind), each text one JSON
// object with "characterize" naming the procedure:
//   run, once after the check:  {"characterize":"beam","format":1,"params":{...}}
//       params: beam {"pan":[from,to,step],"tilt":[...],"per_node":N};
//       range {"target_distance_m","true_m":[from,to,step],"per_step","detector":"MAX"};
//       materials {"samples":[...],"per_sample","reflector_m","sample_m"};
//       visibility {"material","angles":[from,to,step],"distance_m","per_angle"}
//   check (beam only):          {"characterize":"beam","step":"check","seqs":[...]}
//   each step:                  {"characterize":"beam","step":i,"pan_deg":p,"tilt_deg":t,"seqs":[...]}
//       range "true_m"; materials "sample"; visibility "angle_deg" in place of pan/tilt.
// "seqs" lists the frames of the step in order; numbers are written so they read back equal.

#include "frame.h"
#include "procedureparams.h"
#include "radarconfig.h"

#include <cstdint>
#include <functional>
#include <string>
#include <variant>
#include <vector>

namespace radar::characterization {

inline constexpr const char *kAnnotationKind = "wizard_step";

// Who and what the run measured with: the report's "server" and "config".
struct RunContext {
    std::string idn;
    std::string configJson;
    RadarConfig config;
};

struct BeamRun {
    RunContext context;
    BeamParams params;
    std::vector<Frame> checkFrames;
    struct Node {
        double panDeg = 0, tiltDeg = 0;
        std::vector<Frame> frames;
    };
    std::vector<Node> nodes;
};

struct RangeRun {
    RunContext context;
    RangeParams params;
    struct Step {
        double trueM = 0;
        std::vector<Frame> frames;
    };
    std::vector<Step> steps;
};

struct MaterialsRun {
    RunContext context;
    MaterialsParams params;
    struct Step {
        std::string sample;  // "air" for the reference
        std::vector<Frame> frames;
    };
    std::vector<Step> steps;
};

struct VisibilityRun {
    RunContext context;
    VisibilityParams params;
    struct Step {
        double angleDeg = 0;
        std::vector<Frame> frames;
    };
    std::vector<Step> steps;
};

using AnyRun = std::variant<BeamRun, RangeRun, MaterialsRun, VisibilityRun>;

// Annotation texts.
std::string runAnnotation(const BeamParams &p);
std::string runAnnotation(const RangeParams &p);
std::string runAnnotation(const MaterialsParams &p);
std::string runAnnotation(const VisibilityParams &p);
std::string checkAnnotation(const char *procedure, const std::vector<Frame> &frames);
std::string stepAnnotation(int index, const BeamRun::Node &node);
std::string stepAnnotation(int index, const RangeRun::Step &step);
std::string stepAnnotation(int index, const MaterialsRun::Step &step);
std::string stepAnnotation(int index, const VisibilityRun::Step &step);

// A frame of the recording by seq, as a SPECTRUM frame (the host processes recorded IF frames
// with the core chain); false when the recording does not hold it.
using FrameLookup = std::function<bool(std::uint64_t seq, Frame &frame)>;

// Rebuilds the run from the recording's annotation texts of kind kAnnotationKind (in recorded
// order; texts that are not characterization annotations are skipped) and its frames. False
// with `error` (one sentence) when there is no run annotation, one is malformed, or a frame is
// missing.
bool rebuildRun(const std::vector<std::string> &annotations, const RunContext &context, const FrameLookup &frames,
                AnyRun &out, std::string &error);

} // namespace radar::characterization
