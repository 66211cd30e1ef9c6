#pragma once
// The parameters of the four procedures, with cli.md's defaults, and their checks. validate()
// returns one sentence naming the option at fault and what is allowed (empty when fine), in
// the CLI's spelling (--pan, --per-node, ...), so the CLI exits 2 with it and the wizard shows it.

#include "radarconfig.h"

#include <string>
#include <vector>

namespace radar::characterization {

// FROM:TO:STEP in degrees or metres; a single value (from == to) is one position.
struct Sweep {
    double from = 0, to = 0, step = 1;
    std::vector<double> values() const;  // from, from+step, ... up to to (within step/1000)
    // "FROM:TO:STEP" or "VALUE"; false with `error` naming `option` otherwise.
    static bool parse(const std::string &text, const std::string &option, Sweep &out, std::string &error);
    std::string validate(const std::string &option) const;
};

struct BeamParams {
    Sweep pan{-40, 40, 1};
    Sweep tilt{-40, 40, 1};
    int perNode = 10;
    std::string validate() const;
};

struct RangeParams {
    double targetDistanceM = 0;  // sensor's starting position to the target, along boresight (required)
    Sweep trueRange{0.5, 6.0, 0.01};
    int perStep = 10;
    DetectorMode detector = DetectorMode::Max;  // the "measured" estimate; refined is always given
    std::string validate() const;
};

struct MaterialsParams {
    std::vector<std::string> samples;  // measured after the reference `air`
    int perSample = 10;
    double reflectorM = 5.0;           // the thesis' geometry (scene.md: sample at 3 m, reflector at 5 m)
    double sampleM = 3.0;
    std::string validate() const;
};

struct VisibilityParams {
    std::string material;              // for the report and the hand-step text
    Sweep angles{-50, 50, 1};
    double distanceM = 2.0;
    int perAngle = 10;
    std::string validate() const;
};

// Thesis Table 6.1's samples, in its order (scene.md's built-in names).
const std::vector<std::string> &builtinSamples();

// Thesis Table 6.1 itself, for the report's comparison column: "air" (the reference) first.
struct ThesisMaterial {
    std::string name;
    std::string description;    // as the thesis names the sample
    double transmittanceDb = 0;
    double reflectivityDb = 0;
};
const std::vector<ThesisMaterial> &thesisTable61();
const ThesisMaterial *thesisMaterial(const std::string &name);  // nullptr when not in the table

} // namespace radar::characterization
