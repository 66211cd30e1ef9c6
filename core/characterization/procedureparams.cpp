#include "procedureparams.h"

#include "numbertext.h"

#include <cmath>

namespace radar::characterization {
namespace {

constexpr int kMaxPositions = 100000;  // a mesh finer than this is a typo, not an experiment

bool readNumber(const std::string &text, double &out)
{
    return parseNumber(text, out) && std::isfinite(out);
}

std::string countError(const char *option, int n)
{
    if (n >= 1 && n <= 10000)
        return {};
    return std::string(option) + " must be a whole number from 1 to 10000 (frames per position), not " +
           std::to_string(n);
}

} // namespace

std::vector<double> Sweep::values() const
{
    std::vector<double> v;
    if (from == to || step == 0) {
        v.push_back(from);
        return v;
    }
    const double n = std::floor((to - from) / step + 1e-3);
    for (int i = 0; i <= static_cast<int>(std::min(n, static_cast<double>(kMaxPositions))); ++i)
        v.push_back(from + step * i);
    return v;
}

bool Sweep::parse(const std::string &text, const std::string &option, Sweep &out, std::string &error)
{
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (;;) {
        const std::size_t colon = text.find(':', start);
        parts.push_back(text.substr(start, colon == std::string::npos ? std::string::npos : colon - start));
        if (colon == std::string::npos)
            break;
        start = colon + 1;
    }
    Sweep s;
    bool ok = false;
    if (parts.size() == 1 && readNumber(parts[0], s.from)) {
        s.to = s.from;
        s.step = 1;
        ok = true;
    } else if (parts.size() == 3) {
        ok = readNumber(parts[0], s.from) && readNumber(parts[1], s.to) && readNumber(parts[2], s.step);
    }
    if (!ok) {
        error = option + " takes FROM:TO:STEP or one number (e.g. -40:40:1), not \"" + text + "\"";
        return false;
    }
    if (const std::string e = s.validate(option); !e.empty()) {
        error = e;
        return false;
    }
    out = s;
    return true;
}

std::string Sweep::validate(const std::string &option) const
{
    if (!std::isfinite(from) || !std::isfinite(to) || !std::isfinite(step))
        return option + " needs finite numbers";
    if (from == to)
        return {};
    if (!(step > 0))
        return option + " " + shortestText(from) + ":" + shortestText(to) + ":" + shortestText(step) +
               ": the step must be positive";
    if (to < from)
        return option + " " + shortestText(from) + ":" + shortestText(to) + ":" + shortestText(step) +
               ": FROM must not be above TO";
    if ((to - from) / step > kMaxPositions)
        return option + " asks for more than " + std::to_string(kMaxPositions) + " positions";
    return {};
}

std::string BeamParams::validate() const
{
    if (auto e = pan.validate("--pan"); !e.empty())
        return e;
    if (auto e = tilt.validate("--tilt"); !e.empty())
        return e;
    if (pan.values().size() * tilt.values().size() > static_cast<std::size_t>(kMaxPositions))
        return "--pan and --tilt together ask for more than " + std::to_string(kMaxPositions) + " nodes";
    return countError("--per-node", perNode);
}

std::string RangeParams::validate() const
{
    if (!(targetDistanceM > 0) || !std::isfinite(targetDistanceM))
        return "--target-distance must be a positive distance in metres (sensor's start to the target)";
    if (!(trueRange.from > 0))
        return "--from must be a positive range in metres";
    if (trueRange.from != trueRange.to && !(trueRange.step > 0))
        return "--step must be a positive distance in metres";
    if (trueRange.to < trueRange.from)
        return "--to must not be below --from";
    if (auto e = trueRange.validate("--from/--to/--step"); !e.empty())
        return e;
    return countError("--per-step", perStep);
}

std::string MaterialsParams::validate() const
{
    for (const std::string &s : samples) {
        if (s.empty())
            return "--samples has an empty name; give NAME[,NAME...]";
        if (s == "air")
            return "--samples must not name air: the reference without a sample is measured first anyway";
    }
    if (!(reflectorM > sampleM) || !(sampleM > 0))
        return "the reflector must stand behind the sample (reflector " + shortestText(reflectorM) + " m, sample " +
               shortestText(sampleM) + " m)";
    return countError("--per-sample", perSample);
}

std::string VisibilityParams::validate() const
{
    if (auto e = angles.validate("--angles"); !e.empty())
        return e;
    if (std::abs(angles.from) >= 90 || std::abs(angles.to) >= 90)
        return "--angles must stay within -90..90 degrees (the sensor must see the surface's front)";
    if (!(distanceM > 0) || !std::isfinite(distanceM))
        return "--distance must be a positive distance in metres";
    return countError("--per-angle", perAngle);
}

const std::vector<std::string> &builtinSamples()
{
    static const std::vector<std::string> names{"paper", "polystyrene", "cotton", "cardboard", "glass",
                                                "spruce", "aluminium", "ytong", "brick"};
    return names;
}

const std::vector<ThesisMaterial> &thesisTable61()
{
    static const std::vector<ThesisMaterial> table{
        {"air", "Air (reference)", 0.000, -5.963},
        {"paper", "Paper (250 g/m2)", -0.139, -5.742},
        {"polystyrene", "Extruded PS (6 mm)", -0.124, -5.993},
        {"cotton", "Cotton cloth", -1.001, -4.331},
        {"cardboard", "Cardboard (2 mm)", -2.779, -2.875},
        {"glass", "Window glass (1 mm)", -2.688, -2.768},
        {"spruce", "Spruce (18 mm)", -3.893, -5.073},
        {"aluminium", "Al sheet (1 mm)", -6.370, -1.703},
        {"ytong", "YTONG wall (10 cm)", -6.530, -0.371},
        {"brick", "Brick wall (60 cm)", -8.347, -0.558},
    };
    return table;
}

const ThesisMaterial *thesisMaterial(const std::string &name)
{
    for (const ThesisMaterial &m : thesisTable61())
        if (m.name == name)
            return &m;
    return nullptr;
}

} // namespace radar::characterization
