#include "commandhandler.h"

#include "configjson.h"
#include "constanttime.h"
#include "jsonparse.h"
#include "parameters.h"
#include "scpitoken.h"
#include "physics.h"
#include "validation.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace radar::server {

using protocol::ScpiError;
using protocol::ProgramUnit;
using protocol::Parameter;
using namespace protocol::code;

namespace {

const std::vector<std::string_view> kPatterns{"SAW", "TRIangle"};
const std::vector<std::string_view> kWindows{"RECTangular", "HANN", "HAMMing", "BLACkman"};
const std::vector<std::string_view> kModes{"MAXimum", "THReshold", "CFAR"};
const std::vector<std::string_view> kPresets{"DEFault"};

std::string shortForm(std::string_view mnemonic)
{
    std::string s;
    for (char c : mnemonic) {
        if (std::isupper(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)))
            s += c;
    }
    return s;
}


// A number for an integer field: MIN/MAX/DEF, or a decimal that must be an integer; the range
// itself is left to core's validate() so its messages are the ones users see.
ScpiError readIntField(const Parameter &p, std::string_view name, const protocol::NumericLimits &limits, long long &out)
{
    double v = 0;
    protocol::NumericLimits wide{limits.min, limits.max, limits.def};
    if (p.type == Parameter::Type::Token && (matchesMnemonic(p.text, "MINimum") || matchesMnemonic(p.text, "MAXimum") ||
                                             matchesMnemonic(p.text, "DEFault"))) {
        if (ScpiError e = protocol::readNumber(p, name, wide, v); e.failed())
            return e;
    } else if (ScpiError e = protocol::readAnyNumber(p, name, v); e.failed()) {
        return e;
    }
    if (v != std::floor(v))
        return {DataOutOfRange, std::string(name) + " must be an integer, got " + protocol::excerpt(p.text)};
    // The fields are ints: a value beyond int would wrap into range (4294967584 became 288).
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
        return {DataOutOfRange, std::string(name) + " " + protocol::excerpt(p.text) + " is outside " + protocol::formatNumber(limits.min) +
                                    " to " + protocol::formatNumber(limits.max)};
    out = static_cast<long long>(v);
    return {};
}

ScpiError readRealField(const Parameter &p, std::string_view name, const protocol::NumericLimits &limits, double &out)
{
    if (p.type == Parameter::Type::Token && (matchesMnemonic(p.text, "MINimum") || matchesMnemonic(p.text, "MAXimum") ||
                                             matchesMnemonic(p.text, "DEFault")))
        return protocol::readNumber(p, name, limits, out);
    return protocol::readAnyNumber(p, name, out);
}



} // namespace

CommandHandler::CommandHandler(ServerShared &shared) : m_shared(shared), m_engine(*shared.engine)
{
    addCommon();
    addSystem();
    addConfig();
    addMeasurement();
    addMotion();
    addSimulation();
}

void CommandHandler::add(std::string pattern, Handler query, Handler command, Guard guard, bool beforeAuth)
{
    m_table.add(static_cast<int>(m_entries.size()), pattern, static_cast<bool>(query), static_cast<bool>(command));
    m_entries.push_back({std::move(pattern), std::move(query), std::move(command), guard, beforeAuth});
}

std::vector<std::string> CommandHandler::headers() const
{
    std::vector<std::string> out;
    for (const Entry &e : m_entries) {
        if (e.command)
            out.push_back(e.pattern);
        if (e.query)
            out.push_back(e.pattern + "?");
    }
    return out;
}

void CommandHandler::execute(Connection &conn, const ProgramUnit &unit)
{
    execute(conn, ProgramUnit(unit));
}

void CommandHandler::execute(Connection &conn, ProgramUnit &&unit)
{
    if (unit.error.failed()) {
        conn.errors.push(unit.error);
        return;
    }
    auto match = m_table.resolve(unit, conn.path);
    if (match.id < 0) {
        conn.errors.push(match.error);
        return;
    }
    const Entry &entry = m_entries[static_cast<std::size_t>(match.id)];
    if (!m_shared.token.empty() && !conn.authenticated && !entry.beforeAuth) {
        conn.errors.push(CommandProtected, std::string(protocol::standardMessage(CommandProtected)) + "; " + protocol::excerpt(unit.header) +
                                               " needs authentication first: SYSTem:AUTHenticate \"<token>\"");
        return;
    }
    if (!unit.query && entry.guard != Guard::None && m_shared.lockHolder != 0 && m_shared.lockHolder != conn.id) {
        conn.errors.push(CommandProtected, std::string(protocol::standardMessage(CommandProtected)) + "; another connection holds the lock (SYSTem:LOCK:REQuest?); " +
                                               protocol::excerpt(unit.header) + " is refused until it releases it");
        return;
    }
    const Handler &handler = unit.query ? entry.query : entry.command;
    ScpiError e = handler(conn, unit);
    if (e.failed())
        conn.errors.push(e);
}

// ---- common commands and SYSTem --------------------------------------------------------------

void CommandHandler::addCommon()
{
    add("*IDN", [this](Connection &c, const ProgramUnit &u) {
            if (auto e = protocol::expectCount(u, 0); e.failed())
                return e;
            c.sendLine(m_shared.identity);
            return ScpiError{};
        }, nullptr, Guard::None, true);
    add("*RST", nullptr, [this](Connection &, const ProgramUnit &u) {
            if (auto e = protocol::expectCount(u, 0); e.failed())
                return e;
            m_engine.setContinuous(false);
            if (m_engine.backend().fixedConfiguration())
                return ScpiError{};
            return m_engine.setConfig(RadarConfig{});
        }, Guard::Config);
    add("*CLS", nullptr, [](Connection &c, const ProgramUnit &u) {
            if (auto e = protocol::expectCount(u, 0); e.failed())
                return e;
            c.errors.clear();
            return ScpiError{};
        });
    auto waitMotion = [this](Wait::Kind kind) {
        return [this, kind](Connection &c, const ProgramUnit &u) {
            if (auto e = protocol::expectCount(u, 0); e.failed())
                return e;
            c.wait = {};
            c.wait.kind = kind;
            // finishTime is on the device clock, the wait on the wall clock; the device clock
            // runs at least as fast (simulated time), so waiting the rest in wall time suffices.
            c.wait.deadlineS = m_engine.nowS() + std::max(0.0, m_engine.motion().finishTime() - m_engine.deviceNowS());
            c.wait.header = u.header;
            resume(c, m_engine.nowS());
            return ScpiError{};
        };
    };
    add("*OPC", waitMotion(Wait::Kind::Opc), [](Connection &, const ProgramUnit &u) { return protocol::expectCount(u, 0); });
    add("*WAI", nullptr, waitMotion(Wait::Kind::Wai));
}

void CommandHandler::addSystem()
{
    add("SYSTem:ERRor[:NEXT]", [](Connection &c, const ProgramUnit &u) {
            if (auto e = protocol::expectCount(u, 0); e.failed())
                return e;
            c.sendLine(c.errors.popLine());
            return ScpiError{};
        }, nullptr, Guard::None, true);
    add("SYSTem:ERRor:COUNt", [](Connection &c, const ProgramUnit &u) {
            if (auto e = protocol::expectCount(u, 0); e.failed())
                return e;
            c.sendLine(std::to_string(c.errors.count()));
            return ScpiError{};
        }, nullptr);
    add("SYSTem:VERSion", [](Connection &c, const ProgramUnit &u) {
            if (auto e = protocol::expectCount(u, 0); e.failed())
                return e;
            c.sendLine("1999.0");
            return ScpiError{};
        }, nullptr);
    add("SYSTem:HELP:HEADers", [this](Connection &c, const ProgramUnit &u) {
            if (auto e = protocol::expectCount(u, 0); e.failed())
                return e;
            std::string all;
            for (const auto &h : headers())
                all += (all.empty() ? "" : ",") + h;
            c.sendLine(all);
            return ScpiError{};
        }, nullptr);
    add("SYSTem:AUTHenticate", nullptr, [this](Connection &c, const ProgramUnit &u) {
            if (auto e = protocol::expectCount(u, 1); e.failed())
                return e;
            if (u.params[0].type == Parameter::Type::Block)
                return ScpiError{DataTypeError, "the token is a quoted string: SYSTem:AUTHenticate \"<token>\""};
            if (m_shared.token.empty() || protocol::equalsConstantTime(m_shared.token, u.params[0].text)) {
                c.authenticated = true;
                return ScpiError{};
            }
            return wrongToken(c);
        }, Guard::None, true);
    add("SYSTem:LOCK:REQuest", [this](Connection &c, const ProgramUnit &u) {
            if (auto e = protocol::expectCount(u, 0); e.failed())
                return e;
            bool granted = m_shared.lockHolder == 0 || m_shared.lockHolder == c.id;
            if (granted)
                m_shared.lockHolder = c.id;
            c.sendLine(granted ? "1" : "0");
            return ScpiError{};
        }, nullptr);
    add("SYSTem:LOCK:RELease", nullptr, [this](Connection &c, const ProgramUnit &u) {
            if (auto e = protocol::expectCount(u, 0); e.failed())
                return e;
            if (m_shared.lockHolder != 0 && m_shared.lockHolder != c.id)
                return ScpiError{CommandProtected, "the lock is held by another connection; only its holder can release it"};
            m_shared.lockHolder = 0;
            return ScpiError{};
        });
    add("SYSTem:LOCK[:STATe]", [this](Connection &c, const ProgramUnit &u) {
            if (auto e = protocol::expectCount(u, 0); e.failed())
                return e;
            c.sendLine(m_shared.lockHolder == c.id ? "1" : "0");
            return ScpiError{};
        }, nullptr);
    add("SYSTem:LOCK:OWNer", [this](Connection &c, const ProgramUnit &u) {
            if (auto e = protocol::expectCount(u, 0); e.failed())
                return e;
            c.sendLine(m_shared.lockHolder == 0 ? "NONE" : m_shared.lockHolder == c.id ? "SELF" : "OTHER");
            return ScpiError{};
        }, nullptr);
}

// A wrong token is logged once per connection (a client trying tokens must not flood the log);
// the third closes the connection (protocol.md, Access).
ScpiError CommandHandler::wrongToken(Connection &c)
{
    ++c.wrongTokens;
    if (c.wrongTokens == 1 && m_shared.log)
        m_shared.log("client " + std::to_string(c.id) + " (" + c.peer + ") sent a wrong token");
    if (c.wrongTokens >= kMaxWrongTokens)
        c.closing = true; // the server closes it once its output is out
    return ScpiError{CommandProtected, "wrong token; use the first line of the server's token file"};
}

// ---- CONFigure ------------------------------------------------------------------------------

ScpiError CommandHandler::changeConfig(const std::function<ScpiError(RadarConfig &)> &change)
{
    if (m_engine.backend().fixedConfiguration())
        return {SettingsConflict, "backend " + m_engine.backend().model() + " serves the recording's own configuration; it cannot be changed"};
    RadarConfig next = m_engine.config();
    if (ScpiError e = change(next); e.failed())
        return e;
    return m_engine.setConfig(next);
}

// CONFigure:ALL? and CONFigure:DERived? answer the current configuration, or with a config_id
// (extension) the one that had that id: a recorder that first sees a frame of configuration 7
// after the radar moved on to 8 can still store what 7 was, instead of losing the frame.
ScpiError CommandHandler::configOfQuery(const ProgramUnit &unit, RadarConfig &config, std::uint32_t &id) const
{
    if (auto e = protocol::expectCount(unit, 0, 1); e.failed())
        return e;
    if (unit.params.empty()) {
        id = m_engine.currentConfig(config);
        return {};
    }
    std::uint64_t wanted = 0;
    if (auto e = protocol::readUnsigned64(unit.params[0], "config_id", wanted); e.failed())
        return e;
    if (wanted > 0xFFFFFFFFu || !m_engine.configById(static_cast<std::uint32_t>(wanted), config))
        return {protocol::code::DataOutOfRange,
                "config_id " + std::to_string(wanted) + " is not held; allowed: the current one (" +
                    std::to_string(m_engine.configId()) + ") or one of the " +
                    std::to_string(AcquisitionEngine::kConfigHistory) + " before it"};
    id = static_cast<std::uint32_t>(wanted);
    return {};
}

// CONFigure:ALL <json>: several settings in one change (one validation, one config_id), keys as
// CONFigure:ALL? names them; keys left out keep their value.
ScpiError CommandHandler::setAll(const ProgramUnit &u)
{
    if (auto e = protocol::expectCount(u, 1); e.failed())
        return e;
    if (u.params[0].type == Parameter::Type::Token)
        return {DataTypeError, "CONF:ALL takes the JSON object as a quoted string or a block #<d><len><json>"};
    // Core's parser: bad JSON (1e400, nesting beyond 64, syntax) is -224 naming the JSON path,
    // never an exception on the network thread.
    nlohmann::json j;
    std::string error;
    if (!parseJson(u.params[0].text, j, error, {.root = "CONF:ALL"}))
        return {IllegalParameterValue, error};
    if (!j.is_object())
        return {IllegalParameterValue, "CONF:ALL needs a JSON object such as {\"samples\":512,\"divider\":4}"};
    j.erase("config_id"); // as CONF:ALL? answers them: not settings
    j.erase("step");
    return changeConfig([&j](RadarConfig &cfg) {
        RadarConfig next;
        auto errors = fromJson(j, cfg, next);
        if (!errors.empty())
            return ScpiError{errors.front().scpiCode, joinMessages(errors)};
        cfg = next;
        return ScpiError{};
    });
}

void CommandHandler::addConfigField(const std::string &pattern, std::function<std::string(const RadarConfig &)> get,
                                    std::function<ScpiError(RadarConfig &, const Parameter &)> set)
{
    add(pattern, [this, get](Connection &c, const ProgramUnit &u) {
            if (auto e = protocol::expectCount(u, 0); e.failed())
                return e;
            c.sendLine(get(m_engine.config()));
            return ScpiError{};
        }, [this, set](Connection &, const ProgramUnit &u) {
            if (auto e = protocol::expectCount(u, 1); e.failed())
                return e;
            return changeConfig([&](RadarConfig &cfg) { return set(cfg, u.params[0]); });
        }, Guard::Config);
}

void CommandHandler::addConfig()
{
    using L = ConfigLimits;
    addConfigField("CONFigure:DDS:PATTern", [](const RadarConfig &c) { return shortForm(kPatterns[static_cast<int>(c.dds.pattern)]); },
                   [](RadarConfig &c, const Parameter &p) {
                       int i = 0;
                       if (auto e = protocol::readChoice(p, "CONF:DDS:PATT", kPatterns, i); e.failed())
                           return e;
                       c.dds.pattern = static_cast<SweepPattern>(i);
                       return ScpiError{};
                   });
    auto intSetter = [](const char *name, auto limits, auto assign) {
        return [name, limits, assign](RadarConfig &c, const Parameter &p) {
            long long v = 0;
            if (auto e = readIntField(p, name, limits(c), v); e.failed())
                return e;
            assign(c, v);
            return ScpiError{};
        };
    };
    addConfigField("CONFigure:DDS:FSTart", [](const RadarConfig &c) { return std::to_string(c.dds.fstart); },
                   intSetter("CONF:DDS:FST", [](const RadarConfig &c) {
                       return protocol::NumericLimits{double(L::fstartMin()), double(L::fstartMax(c.dds.bandwidthHz)), 3932160.0};
                   }, [](RadarConfig &c, long long v) { c.dds.fstart = v; }));
    addConfigField("CONFigure:DDS:SLOPe", [](const RadarConfig &c) { return std::to_string(c.dds.slope); },
                   intSetter("CONF:DDS:SLOP", [](const RadarConfig &) { return protocol::NumericLimits{L::slopeMin, L::slopeMax, 128}; },
                             [](RadarConfig &c, long long v) { c.dds.slope = static_cast<int>(v); }));
    addConfigField("CONFigure:DDS:NINCr", [](const RadarConfig &c) { return std::to_string(c.dds.nincr); },
                   intSetter("CONF:DDS:NINC", [](const RadarConfig &) { return protocol::NumericLimits{L::nincrMin, L::nincrMax, 512}; },
                             [](RadarConfig &c, long long v) { c.dds.nincr = static_cast<int>(v); }));
    addConfigField("CONFigure:DDS:BWIDth", [](const RadarConfig &c) { return protocol::formatNumber(c.dds.bandwidthHz); },
                   [](RadarConfig &c, const Parameter &p) {
                       protocol::NumericLimits lim{c.dds.nincr * kDdsFrequencyUnitHz, kBandHighHz - kBandLowHz, 250.0e6};
                       double v = 0;
                       if (auto e = readRealField(p, "CONF:DDS:BWID", lim, v); e.failed())
                           return e;
                       c.dds.bandwidthHz = v;
                       return ScpiError{};
                   });
    add("CONFigure:DDS:STEP", [this](Connection &c, const ProgramUnit &u) {
            if (auto e = protocol::expectCount(u, 0); e.failed())
                return e;
            c.sendLine(std::to_string(derive(m_engine.config()).step));
            return ScpiError{};
        }, nullptr);
    addConfigField("CONFigure:ADC:DIVider", [](const RadarConfig &c) { return std::to_string(c.adc.divider); },
                   intSetter("CONF:ADC:DIV", [](const RadarConfig &) { return protocol::NumericLimits{L::dividerMin, L::dividerMax, 8}; },
                             [](RadarConfig &c, long long v) { c.adc.divider = static_cast<int>(v); }));
    addConfigField("CONFigure:ADC:SAMPles", [](const RadarConfig &c) { return std::to_string(c.adc.samples); },
                   intSetter("CONF:ADC:SAMP", [](const RadarConfig &c) {
                       return protocol::NumericLimits{L::samplesMin, double(kCaptureBufferSamples / std::max(1, c.adc.divider)), 288};
                   }, [](RadarConfig &c, long long v) { c.adc.samples = static_cast<int>(v); }));
    addConfigField("CONFigure:PROCessing:WINDow", [](const RadarConfig &c) { return shortForm(kWindows[static_cast<int>(c.processing.window)]); },
                   [](RadarConfig &c, const Parameter &p) {
                       int i = 0;
                       if (auto e = protocol::readChoice(p, "CONF:PROC:WIND", kWindows, i); e.failed())
                           return e;
                       c.processing.window = static_cast<WindowKind>(i);
                       return ScpiError{};
                   });
    addConfigField("CONFigure:PROCessing:PADding", [](const RadarConfig &c) { return std::to_string(c.processing.padding); },
                   intSetter("CONF:PROC:PAD", [](const RadarConfig &) { return protocol::NumericLimits{L::paddingMin, L::paddingMax, 1}; },
                             [](RadarConfig &c, long long v) { c.processing.padding = static_cast<int>(v); }));
    addConfigField("CONFigure:DETector:MODE", [](const RadarConfig &c) { return shortForm(kModes[static_cast<int>(c.detector.mode)]); },
                   [](RadarConfig &c, const Parameter &p) {
                       int i = 0;
                       if (auto e = protocol::readChoice(p, "CONF:DET:MODE", kModes, i); e.failed())
                           return e;
                       c.detector.mode = static_cast<DetectorMode>(i);
                       return ScpiError{};
                   });
    addConfigField("CONFigure:DETector:THReshold", [](const RadarConfig &c) { return protocol::formatNumber(c.detector.thresholdDb); },
                   [](RadarConfig &c, const Parameter &p) {
                       protocol::NumericLimits lim{L::thresholdMinDb, L::thresholdMaxDb, DetectorConfig{}.thresholdDb};
                       double v = 0;
                       if (auto e = readRealField(p, "CONF:DET:THR", lim, v); e.failed())
                           return e;
                       c.detector.thresholdDb = v;
                       return ScpiError{};
                   });
    add("CONFigure:PRESet", nullptr, [this](Connection &, const ProgramUnit &u) {
            if (auto e = protocol::expectCount(u, 1); e.failed())
                return e;
            int i = 0;
            if (auto e = protocol::readChoice(u.params[0], "CONF:PRES", kPresets, i); e.failed())
                return e;
            return changeConfig([](RadarConfig &c) {
                c = RadarConfig{};
                return ScpiError{};
            });
        }, Guard::Config);
    add("CONFigure:ALL", [this](Connection &c, const ProgramUnit &u) {
            RadarConfig cfg;
            std::uint32_t id = 0;
            if (auto e = configOfQuery(u, cfg, id); e.failed())
                return e;
            c.sendLine(toJson(cfg, id).dump());
            return ScpiError{};
        }, [this](Connection &, const ProgramUnit &u) { return setAll(u); }, Guard::Config);
    add("CONFigure:DERived", [this](Connection &c, const ProgramUnit &u) {
            RadarConfig cfg;
            std::uint32_t id = 0;
            if (auto e = configOfQuery(u, cfg, id); e.failed())
                return e;
            c.sendLine(toJson(derive(cfg)).dump());
            return ScpiError{};
        }, nullptr);
}

} // namespace radar::server
