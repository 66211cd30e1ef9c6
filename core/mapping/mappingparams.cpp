#include "mappingparams.h"

#include "jsonparse.h"
#include "numbertext.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <variant>
#include <vector>

namespace radar::mapping {

namespace {

using Member = std::variant<double MappingParams::*, int MappingParams::*, bool MappingParams::*>;

struct Field {
    const char *name;
    Member member;
};

const std::vector<Field> &fields()
{
    static const std::vector<Field> table = {
        {"resolutionM", &MappingParams::resolutionM},
        {"tileCells", &MappingParams::tileCells},
        {"maxMapMB", &MappingParams::maxMapMB},
        {"beamWidthDeg", &MappingParams::beamWidthDeg},
        {"rangeMinM", &MappingParams::rangeMinM},
        {"rangeMaxM", &MappingParams::rangeMaxM},
        {"exactArc", &MappingParams::exactArc},
        {"sharpenWidth", &MappingParams::sharpenWidth},
        {"thresholdDb", &MappingParams::thresholdDb},
        {"occupiedHitOffset", &MappingParams::occupiedHitOffset},
        {"occupiedMissOffset", &MappingParams::occupiedMissOffset},
        {"freeHitOffset", &MappingParams::freeHitOffset},
        {"freeMissOffset", &MappingParams::freeMissOffset},
        {"interpolationStepM", &MappingParams::interpolationStepM},
        {"useNormals", &MappingParams::useNormals},
        {"cosExponent", &MappingParams::cosExponent},
        {"normalsFromTargets", &MappingParams::normalsFromTargets},
        {"useRangeWeight", &MappingParams::useRangeWeight},
        {"rangeFalloff", &MappingParams::rangeFalloff},
        {"useConfidenceLimit", &MappingParams::useConfidenceLimit},
        {"directionBinDeg", &MappingParams::directionBinDeg},
        {"pMinAllDirections", &MappingParams::pMinAllDirections},
        {"clampMin", &MappingParams::clampMin},
        {"clampMax", &MappingParams::clampMax},
        {"focusHistory", &MappingParams::focusHistory},
        {"focusHistoryStepDeg", &MappingParams::focusHistoryStepDeg},
        {"focusHistoryStepM", &MappingParams::focusHistoryStepM},
        {"focusCandidateStepDeg", &MappingParams::focusCandidateStepDeg},
        {"focusSpan", &MappingParams::focusSpan},
        {"focusResidualDb", &MappingParams::focusResidualDb},
        {"focusMaxTargets", &MappingParams::focusMaxTargets},
        {"focusMinViews", &MappingParams::focusMinViews},
        {"focusAmbiguity", &MappingParams::focusAmbiguity},
        {"focusAngularSigmaDeg", &MappingParams::focusAngularSigmaDeg},
        {"focusSharpDeg", &MappingParams::focusSharpDeg},
        {"focusHitLogOdds", &MappingParams::focusHitLogOdds},
        {"focusFreeLogOdds", &MappingParams::focusFreeLogOdds},
        {"focusFreeMarginM", &MappingParams::focusFreeMarginM},
        {"focusPassDb", &MappingParams::focusPassDb},
        {"focusNormalDeg", &MappingParams::focusNormalDeg},
        {"focusNormalFalloff", &MappingParams::focusNormalFalloff},
        {"focusLevelSpanDb", &MappingParams::focusLevelSpanDb},
        {"focusStrongDb", &MappingParams::focusStrongDb},
        {"focusNoveltyM", &MappingParams::focusNoveltyM},
        {"focusNoveltyDeg", &MappingParams::focusNoveltyDeg},
        {"focusNoveltyAlong", &MappingParams::focusNoveltyAlong},
        {"focusNoveltyAlongDeg", &MappingParams::focusNoveltyAlongDeg},
        {"focusClampMin", &MappingParams::focusClampMin},
        {"focusClampMax", &MappingParams::focusClampMax},
        {"focusBoresightShare", &MappingParams::focusBoresightShare},
        {"focusBoresightMaxDeg", &MappingParams::focusBoresightMaxDeg},
        {"focusRangeRefM", &MappingParams::focusRangeRefM},
        {"focusBridgeM", &MappingParams::focusBridgeM},
        {"focusFreeMapWalls", &MappingParams::focusFreeMapWalls},
        {"focusFreeRayDeg", &MappingParams::focusFreeRayDeg},
        {"focusBridgeDeg", &MappingParams::focusBridgeDeg},
        {"focusBridgeFreeP", &MappingParams::focusBridgeFreeP},
        {"focusShadowP", &MappingParams::focusShadowP},
        {"focusShadowMarginM", &MappingParams::focusShadowMarginM},
        {"focusShadowWidthCells", &MappingParams::focusShadowWidthCells},
        {"focusShadowClipDeg", &MappingParams::focusShadowClipDeg},
        {"focusShadowClipDepthM", &MappingParams::focusShadowClipDepthM},
        {"focusFreeThroughExp", &MappingParams::focusFreeThroughExp},
        {"focusFreeBeyondScale", &MappingParams::focusFreeBeyondScale},
        {"focusFreeBeyondM", &MappingParams::focusFreeBeyondM},
        {"focusMissRangeM", &MappingParams::focusMissRangeM},
        {"focusMissArcDeg", &MappingParams::focusMissArcDeg},
        {"focusFlankMissDeg", &MappingParams::focusFlankMissDeg},
        {"focusFlankMissShare", &MappingParams::focusFlankMissShare},
        {"focusOtherFaceDeg", &MappingParams::focusOtherFaceDeg},
        {"focusStartSpanShare", &MappingParams::focusStartSpanShare},
    };
    return table;
}

std::string knownKeys()
{
    std::string s;
    for (const Field &f : fields())
        s += (s.empty() ? "" : ", ") + std::string(f.name);
    return s;
}

// Sets one field from a JSON value; returns an error sentence or "".
std::string assign(const Field &f, const nlohmann::json &v, MappingParams &p)
{
    // describeJson, not dump(): the value may be huge, or deep enough to overflow the stack.
    const std::string key = f.name;
    if (auto d = std::get_if<double MappingParams::*>(&f.member)) {
        if (!v.is_number())
            return key + ": expected a number, got " + describeJson(v);
        p.*(*d) = v.get<double>();
    } else if (auto i = std::get_if<int MappingParams::*>(&f.member)) {
        if (!v.is_number_integer())
            return key + ": expected an integer, got " + describeJson(v);
        // An unsigned value beyond int64 must not wrap to a small negative one on the way in.
        const bool tooLarge = v.is_number_unsigned() && v.get<unsigned long long>() > 1000000ULL;
        if (tooLarge || v.get<long long>() < -1000000 || v.get<long long>() > 1000000)
            return key + ": " + describeJson(v) + " is out of range";
        p.*(*i) = static_cast<int>(v.get<long long>());
    } else if (auto b = std::get_if<bool MappingParams::*>(&f.member)) {
        if (!v.is_boolean())
            return key + ": expected true or false, got " + describeJson(v);
        p.*(*b) = v.get<bool>();
    }
    return {};
}

std::string range(const char *key, double v, double lo, double hi, const char *allowed)
{
    if (!std::isfinite(v) || v < lo || v > hi)
        return std::string(key) + ": " + numberText(v) + " is not allowed; allowed: " + allowed; // C locale
    return {};
}

} // namespace

int MappingParams::directionBins() const
{
    return static_cast<int>(std::ceil(360.0 / directionBinDeg - 1e-9));
}

std::string validate(const MappingParams &p)
{
    const std::string checks[] = {
        range("resolutionM", p.resolutionM, 0.005, 5.0, "0.005 to 5 m"),
        range("tileCells", p.tileCells, 8, 1024, "8 to 1024 cells"),
        range("maxMapMB", p.maxMapMB, 1.0, 1048576.0, "1 to 1048576 MB"),
        range("beamWidthDeg", p.beamWidthDeg, 1.0, 120.0, "1 to 120 degrees"),
        range("rangeMinM", p.rangeMinM, 0.0, 1000.0, "0 to 1000 m"),
        range("rangeMaxM", p.rangeMaxM, 0.1, 1000.0, "0.1 to 1000 m"),
        p.rangeMaxM <= p.rangeMinM ? std::string("rangeMaxM: must be greater than rangeMinM") : std::string(),
        range("sharpenWidth", p.sharpenWidth, 1, 255, "1 to 255 bins"),
        range("thresholdDb", p.thresholdDb, -200.0, 200.0, "-200 to 200 dB"),
        range("occupiedHitOffset", p.occupiedHitOffset, 0.0, 0.5, "0 to 0.5"),
        range("occupiedMissOffset", p.occupiedMissOffset, 0.0, 0.5, "0 to 0.5"),
        range("freeHitOffset", p.freeHitOffset, 0.0, 0.5, "0 to 0.5"),
        range("freeMissOffset", p.freeMissOffset, 0.0, 0.5, "0 to 0.5"),
        range("interpolationStepM", p.interpolationStepM, 0.0, 10.0, "0 (half a cell) to 10 m"),
        range("cosExponent", p.cosExponent, 0.0, 100.0, "0 to 100"),
        range("rangeFalloff", p.rangeFalloff, 1.0, 1000.0, "1 (no falloff) to 1000"),
        range("directionBinDeg", p.directionBinDeg, 22.5, 360.0, "22.5 to 360 degrees (at most 16 bins)"),
        range("pMinAllDirections", p.pMinAllDirections, 0.0001, 0.5, "0.0001 to 0.5"),
        range("clampMin", p.clampMin, 0.0001, 0.4999, "0.0001 to 0.4999"),
        range("clampMax", p.clampMax, 0.5001, 0.9999, "0.5001 to 0.9999"),
        range("focusHistory", p.focusHistory, 1, 1024, "1 to 1024 views"),
        range("focusHistoryStepDeg", p.focusHistoryStepDeg, 0.0, 90.0, "0 to 90 degrees"),
        range("focusHistoryStepM", p.focusHistoryStepM, 0.0, 10.0, "0 to 10 m"),
        range("focusCandidateStepDeg", p.focusCandidateStepDeg, 0.05, 10.0, "0.05 to 10 degrees"),
        range("focusSpan", p.focusSpan, 0.1, 3.0, "0.1 to 3 half widths"),
        range("focusResidualDb", p.focusResidualDb, 0.1, 60.0, "0.1 to 60 dB"),
        range("focusMaxTargets", p.focusMaxTargets, 1, 64, "1 to 64 targets"),
        range("focusMinViews", p.focusMinViews, 0.0, 1024.0, "0 to 1024 views"),
        range("focusAmbiguity", p.focusAmbiguity, 0.0, 1024.0, "0 to 1024 views"),
        range("focusAngularSigmaDeg", p.focusAngularSigmaDeg, 0.01, 30.0, "0.01 to 30 degrees"),
        range("focusSharpDeg", p.focusSharpDeg, 0.01, 180.0, "0.01 to 180 degrees"),
        range("focusHitLogOdds", p.focusHitLogOdds, 0.0, 10.0, "0 to 10"),
        range("focusFreeLogOdds", p.focusFreeLogOdds, 0.0, 10.0, "0 to 10"),
        range("focusFreeMarginM", p.focusFreeMarginM, 0.0, 10.0, "0 to 10 m"),
        range("focusPassDb", p.focusPassDb, -200.0, 0.0, "-200 to 0 dB"),
        range("focusNormalDeg", p.focusNormalDeg, 0.1, 180.0, "0.1 to 180 degrees"),
        range("focusNormalFalloff", p.focusNormalFalloff, 0.0, 4.0, "0 (off) to 4"),
        range("focusLevelSpanDb", p.focusLevelSpanDb, 0.1, 200.0, "0.1 to 200 dB"),
        range("focusStrongDb", p.focusStrongDb, 0.0, 200.0, "0 to 200 dB"),
        range("focusNoveltyM", p.focusNoveltyM, 0.0001, 100.0, "0.0001 to 100 m"),
        range("focusNoveltyDeg", p.focusNoveltyDeg, 0.001, 360.0, "0.001 to 360 degrees"),
        range("focusNoveltyAlong", p.focusNoveltyAlong, 0.0, 1.0, "0 to 1"),
        range("focusNoveltyAlongDeg", p.focusNoveltyAlongDeg, 0.0, 90.0, "0 to 90 degrees"),
        range("focusClampMin", p.focusClampMin, 0.0001, 0.4999, "0.0001 to 0.4999"),
        range("focusClampMax", p.focusClampMax, 0.5001, 0.9999, "0.5001 to 0.9999"),
        range("focusBoresightShare", p.focusBoresightShare, 0.0, 10.0, "0 (off) to 10"),
        range("focusBoresightMaxDeg", p.focusBoresightMaxDeg, 0.0, 90.0, "0 to 90 degrees"),
        range("focusRangeRefM", p.focusRangeRefM, 0.0, 100.0, "0 (off) to 100 m"),
        range("focusFreeRayDeg", p.focusFreeRayDeg, 0.05, 30.0, "0.05 to 30 degrees"),
        range("focusBridgeM", p.focusBridgeM, 0.0, 5.0, "0 (off) to 5 m"),
        range("focusBridgeDeg", p.focusBridgeDeg, 0.1, 45.0, "0.1 to 45 degrees"),
        range("focusBridgeFreeP", p.focusBridgeFreeP, 0.0001, 0.5, "0.0001 to 0.5"),
        range("focusShadowP", p.focusShadowP, 0.5, 1.0, "0.5 to 1 (off)"),
        range("focusShadowMarginM", p.focusShadowMarginM, 0.0, 10.0, "0 to 10 m"),
        range("focusShadowWidthCells", p.focusShadowWidthCells, 0, 10, "0 to 10 cells"),
        range("focusShadowClipDeg", p.focusShadowClipDeg, 0.0, 10.0, "0 (off) to 10 degrees"),
        range("focusShadowClipDepthM", p.focusShadowClipDepthM, 0.0, 25.0, "0 (any) to 25 m"),
        range("focusFreeThroughExp", p.focusFreeThroughExp, 0.0, 10.0, "0 to 10"),
        range("focusFreeBeyondScale", p.focusFreeBeyondScale, 0.0, 1000.0, "0 (off) to 1000"),
        range("focusFreeBeyondM", p.focusFreeBeyondM, 0.0, 25.0, "0 to 25 m"),
        range("focusMissRangeM", p.focusMissRangeM, 0.0, 100.0, "0 to 100 m"),
        range("focusMissArcDeg", p.focusMissArcDeg, 0.0, 180.0, "0 (off) to 180 deg"),
        range("focusFlankMissDeg", p.focusFlankMissDeg, 0.0, 90.0, "0 (off) to 90 deg"),
        range("focusFlankMissShare", p.focusFlankMissShare, 0.0, 1.0, "0 to 1 (1 = off)"),
        range("focusOtherFaceDeg", p.focusOtherFaceDeg, 0.0, 180.0, "0 (off) to 180 deg"),
        range("focusStartSpanShare", p.focusStartSpanShare, 0.0, 10.0, "0 (off) to 10"),
    };
    for (const std::string &c : checks)
        if (!c.empty())
            return c;
    const double cells = p.rangeMaxM / p.resolutionM;
    if (cells > 20000)
        return "rangeMaxM / resolutionM: " + numberText(cells) + " cells per beam is too many; allowed: at most 20000";
    return {};
}

bool paramsFromJson(const nlohmann::json &json, MappingParams &out, std::string &error)
{
    if (!json.is_object()) {
        error = "mapping parameters: expected a JSON object of named values";
        return false;
    }
    MappingParams p = out;
    for (const auto &[key, value] : json.items()) {
        const Field *field = nullptr;
        for (const Field &f : fields())
            if (key == f.name)
                field = &f;
        if (!field) {
            error = shortText(key) + ": unknown mapping parameter; known: " + knownKeys();
            return false;
        }
        if (std::string e = assign(*field, value, p); !e.empty()) {
            error = e;
            return false;
        }
    }
    if (std::string e = validate(p); !e.empty()) {
        error = e;
        return false;
    }
    out = p;
    return true;
}

bool loadParamsFile(const std::string &path, MappingParams &out, std::string &error)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        error = path + ": cannot open the mapping parameter file";
        return false;
    }
    std::ostringstream text;
    text << in.rdbuf();
    // Core's parser: 1e400, deep nesting and syntax errors are one sentence with the JSON path.
    nlohmann::json json;
    if (!parseJson(text.str(), json, error, {.root = "mapping parameters"})) {
        error = path + ": " + error;
        return false;
    }
    if (!paramsFromJson(json, out, error)) {
        error = path + ": " + error;
        return false;
    }
    return true;
}

nlohmann::json paramsToJson(const MappingParams &p)
{
    nlohmann::json j = nlohmann::json::object();
    for (const Field &f : fields())
        std::visit([&](auto m) { j[f.name] = p.*m; }, f.member);
    return j;
}

} // namespace radar::mapping
