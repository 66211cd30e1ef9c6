#include "characterizeoptions.h"

#include "configjson.h"
#include "jsonparse.h"
#include "numbertext.h"
#include "syncclient.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace radar::characterize {

namespace {

using characterization::Sweep;
using Action = ParseResult::Action;

const std::set<std::string> kProcedures = {"beam", "range", "materials", "visibility", "analyse"};

// Which procedures take an option ("*" = every procedure that talks to a radar).
struct OptionSpec {
    const char *name;
    const char *procedures;
    bool takesValue;
};

const OptionSpec kOptions[] = {
    {"--connect", "*", true},        {"--token-file", "*", true},  {"--out", "all", true},
    {"--pdf", "all", true},          {"--csv", "all", true},       {"--recording", "all", true},
    {"--config", "*", true},         {"--auto", "*", false},       {"--quiet", "all", false},
    {"--pan", "beam", true},         {"--tilt", "beam", true},     {"--per-node", "beam", true},
    {"--target-distance", "range", true}, {"--from", "range", true}, {"--to", "range", true},
    {"--step", "range", true},       {"--per-step", "range", true}, {"--detector", "range", true},
    {"--save-calibration", "range,analyse", true},
    {"--samples", "materials", true}, {"--per-sample", "materials", true},
    {"--material", "visibility", true}, {"--angles", "visibility", true},
    {"--distance", "visibility", true}, {"--per-angle", "visibility", true},
};

const OptionSpec *findOption(const std::string &name)
{
    for (const auto &o : kOptions) {
        if (name == o.name)
            return &o;
    }
    return nullptr;
}

bool appliesTo(const OptionSpec &o, const std::string &procedure)
{
    const std::string p = o.procedures;
    if (p == "all")
        return true;
    if (p == "*")
        return procedure != "analyse";
    if (p == "range,analyse")
        return procedure == "range" || procedure == "analyse";
    return p == procedure;
}

ParseResult bad(std::string message)
{
    return {Action::BadUsage, std::move(message)};
}

bool parseCount(const std::string &text, int &out)
{
    long long v = 0;
    if (!parseInteger(text, v) || v < 1 || v > 1000000)
        return false;
    out = static_cast<int>(v);
    return true;
}

bool parseMetres(const std::string &text, double &out)
{
    return parseNumber(text, out);
}

bool parseSamples(const std::string &text, std::vector<std::string> &out, std::string &error)
{
    out.clear();
    std::stringstream in(text);
    std::string name;
    std::set<std::string> seen;
    while (std::getline(in, name, ',')) {
        if (name.empty()) {
            error = "--samples needs names separated by single commas, e.g. --samples glass,brick; got '" + text + "'";
            return false;
        }
        if (name == "air") {
            error = "--samples: 'air' is the reference without a sample, measured first anyway; name only the samples";
            return false;
        }
        if (!seen.insert(name).second) {
            error = "--samples names '" + name + "' twice; each sample is measured once";
            return false;
        }
        out.push_back(name);
    }
    if (out.empty() || text.back() == ',') {
        error = "--samples needs names separated by single commas, e.g. --samples glass,brick; got '" + text + "'";
        return false;
    }
    return true;
}

// One value option into the options; an empty result means fine.
std::string applyValue(const std::string &name, const std::string &v, CharacterizeOptions &o)
{
    std::string error;
    const auto count = [&](int &field, const char *what) {
        return parseCount(v, field) ? std::string()
                                    : name + " needs a whole number of " + what + " of at least 1, got '" + v + "'";
    };
    const auto metres = [&](double &field) {
        return parseMetres(v, field) ? std::string() : name + " needs a distance in metres such as 1.5, got '" + v + "'";
    };
    const auto sweep = [&](Sweep &field) {
        return Sweep::parse(v, name, field, error) ? std::string() : error;
    };
    if (name == "--connect") {
        std::string host;
        std::uint16_t port = 0;
        o.connect = v;
        return client::splitHostPort(v, host, port, error) ? std::string() : "--connect: " + error;
    }
    if (name == "--token-file") { o.tokenFile = v; return {}; }
    if (name == "--out") { o.out = v; return {}; }
    if (name == "--pdf") { o.pdf = v; return {}; }
    if (name == "--save-calibration") { o.saveCalibration = v; return {}; }
    if (name == "--csv") { o.csv = v; return {}; }
    if (name == "--recording") { o.recording = v; return {}; }
    if (name == "--config") { o.configPath = v; return {}; }
    if (name == "--pan") return sweep(o.beam.pan);
    if (name == "--tilt") return sweep(o.beam.tilt);
    if (name == "--per-node") return count(o.beam.perNode, "frames");
    if (name == "--target-distance") return metres(o.range.targetDistanceM);
    if (name == "--from") return metres(o.range.trueRange.from);
    if (name == "--to") return metres(o.range.trueRange.to);
    if (name == "--step") return metres(o.range.trueRange.step);
    if (name == "--per-step") return count(o.range.perStep, "frames");
    if (name == "--detector") {
        if (v == "max") o.range.detector = DetectorMode::Max;
        else if (v == "threshold") o.range.detector = DetectorMode::Threshold;
        else if (v == "cfar") o.range.detector = DetectorMode::Cfar;
        else return "--detector must be max, threshold or cfar, got '" + v + "'";
        return {};
    }
    if (name == "--samples") return parseSamples(v, o.materials.samples, error) ? std::string() : error;
    if (name == "--per-sample") return count(o.materials.perSample, "frames");
    if (name == "--material") {
        o.visibility.material = v;
        return v.empty() ? "--material needs a name, e.g. --material brick" : std::string();
    }
    if (name == "--angles") return sweep(o.visibility.angles);
    if (name == "--distance") return metres(o.visibility.distanceM);
    if (name == "--per-angle") return count(o.visibility.perAngle, "frames");
    return "unknown option '" + name + "'";
}

// --config FILE: read now and checked against the configuration model, so a bad key is a usage
// error before anything moves.
std::string readConfig(CharacterizeOptions &o)
{
    std::ifstream in(o.configPath, std::ios::binary);
    if (!in)
        return "--config: cannot read " + o.configPath;
    std::stringstream text;
    text << in.rdbuf();
    o.configText = text.str();
    nlohmann::json j;
    std::string error;
    if (!parseJson(o.configText, j, error, {.root = o.configPath}) || !j.is_object())
        return "--config: " + (error.empty() ? o.configPath + " holds no JSON object" : error);
    RadarConfig checked;
    const auto errors = fromJson(j, RadarConfig{}, checked);
    if (!errors.empty())
        return "--config: " + o.configPath + ": " + errors.front().message;
    o.configText = j.dump();
    return {};
}

std::string validateProcedure(const CharacterizeOptions &o, const std::set<std::string> &given)
{
    if (o.procedure == "analyse") {
        if (o.recording.empty())
            return "analyse needs --recording FILE, the recording of an earlier run";
        return {};
    }
    if (o.connect.empty())
        return o.procedure + " needs --connect HOST:PORT, the radar server";
    if (o.procedure == "beam")
        return o.beam.validate();
    if (o.procedure == "range") {
        if (!given.count("--target-distance"))
            return "range needs --target-distance M, the distance from the sensor's starting position to the target along boresight";
        return o.range.validate();
    }
    if (o.procedure == "materials") {
        if (o.materials.samples.empty())
            return "materials needs --samples NAME[,NAME...], e.g. --samples " + [] {
                std::string all;
                for (const auto &s : characterization::builtinSamples())
                    all += (all.empty() ? "" : ",") + s;
                return all;
            }();
        return o.materials.validate();
    }
    if (o.visibility.material.empty())
        return "visibility needs --material NAME, the surface's material (e.g. --material brick)";
    return o.visibility.validate();
}

} // namespace

const char *usageText()
{
    return "Usage: radar-characterize beam|range|materials|visibility --connect HOST:PORT --out REPORT.json\n"
           "           [--token-file F] [--pdf REPORT.pdf] [--csv REPORT.csv] [--recording FILE]\n"
           "           [--config CONFIG.json] [--auto] [procedure options]\n"
           "       radar-characterize analyse --recording FILE --out REPORT.json [--csv REPORT.csv] [--pdf REPORT.pdf]\n"
           "           [--save-calibration CAL.json]\n"
           "Runs a characterization procedure against a radar server, records every frame it uses\n"
           "(FILE, default REPORT.radrec beside the report) and writes the report (docs/cli.md).\n"
           "  --auto                 do the hand steps with the simulator (SIMulation:SAMPle/SENSor);\n"
           "                         without it each hand step asks on stderr and waits for Enter\n"
           "  --quiet                no progress lines\n"
           "beam:       --pan FROM:TO:STEP [-40:40:1]  --tilt FROM:TO:STEP [-40:40:1] (degrees; one\n"
           "            number scans a cross-section)  --per-node N [10]\n"
           "range:      --target-distance M (required)  --from M [0.5]  --to M [6]  --step M [0.01]\n"
           "            --per-step N [10]  --detector max|threshold|cfar [max]\n"
           "            --save-calibration CAL.json  the fit (measured = scale * true + offset) as the\n"
           "            range calibration the workbench and radar-map --range-calibration apply\n"
           "materials:  --samples NAME[,NAME...] (required)  --per-sample N [10]\n"
           "visibility: --material NAME (required)  --angles FROM:TO:STEP [-50:50:1]  --distance M [2]\n"
           "            --per-angle N [10]\n"
           "  --help, --version\n"
           "Exit status: 0 done, 1 runtime failure (the recording keeps what was measured), 2 bad usage.\n";
}

ParseResult parseOptions(int argc, const char *const *argv, CharacterizeOptions &o)
{
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--help" || a == "-h")
            return {Action::Help, {}};
        if (a == "--version")
            return {Action::Version, {}};
    }
    if (argc < 2)
        return bad("name a procedure: beam, range, materials, visibility or analyse");
    o.procedure = argv[1];
    if (!kProcedures.count(o.procedure))
        return bad(o.procedure.rfind("--", 0) == 0
                       ? "the procedure comes first: beam, range, materials, visibility or analyse, got '" + o.procedure + "'"
                       : "unknown procedure '" + o.procedure + "'; use beam, range, materials, visibility or analyse");
    std::set<std::string> given;
    for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i];
        const OptionSpec *spec = findOption(a);
        if (!spec)
            return bad("unknown option '" + a + "'");
        if (!appliesTo(*spec, o.procedure))
            return bad(a + " is not an option of " + o.procedure +
                       (std::string(spec->procedures) == "*" ? "" : std::string(" (it belongs to ") + spec->procedures + ")"));
        if (!given.insert(a).second)
            return bad(a + " is given twice");
        if (!spec->takesValue) {
            (a == "--auto" ? o.autoSteps : o.quiet) = true;
            continue;
        }
        if (i + 1 >= argc)
            return bad(a + " needs a value");
        if (std::string e = applyValue(a, argv[++i], o); !e.empty())
            return bad(e);
    }
    if (o.out.empty())
        return bad("missing --out REPORT.json, where the report goes");
    if (!o.configPath.empty()) {
        if (std::string e = readConfig(o); !e.empty())
            return bad(e);
    }
    if (std::string e = validateProcedure(o, given); !e.empty())
        return bad(e);
    if (o.procedure != "analyse" && !o.recording.empty() && std::filesystem::exists(o.recording))
        return bad("--recording " + o.recording + " already exists; a recording is never overwritten, name a new file");
    return {};
}

std::string defaultRecordingPath(const std::string &reportPath)
{
    std::filesystem::path p(reportPath);
    std::filesystem::path base = p.parent_path() / p.stem();
    std::filesystem::path candidate = base;
    candidate += ".radrec";
    for (int n = 2; std::filesystem::exists(candidate) && n < 10000; ++n) {
        candidate = base;
        candidate += std::string("-").append(std::to_string(n)).append(".radrec");
    }
    return candidate.string();
}

} // namespace radar::characterize
