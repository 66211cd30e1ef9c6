// CommandHandler, second part: measurement, fetch, pose, motion devices and simulation.
#include "commandhandler.h"

#include "numbertext.h"
#include "parameters.h"
#include "scpitoken.h"

#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <memory>

namespace radar::server {

using protocol::ScpiError;
using protocol::ProgramUnit;
using protocol::Parameter;
using namespace protocol::code;

namespace {

// seq is a uint64 (protocol.md, Frame block): its whole range, read exactly.
ScpiError readSeqParam(const Parameter &p, std::uint64_t &out)
{
    return protocol::readUnsigned64(p, "after_seq", out);
}

ScpiError readNumbers(const ProgramUnit &unit, const std::vector<const char *> &names, std::vector<double> &out)
{
    if (ScpiError e = protocol::expectCount(unit, names.size()); e.failed())
        return e;
    out.resize(names.size());
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (ScpiError e = protocol::readAnyNumber(unit.params[i], names[i], out[i]); e.failed())
            return e;
    }
    return {};
}

std::string formatPoseValue(float v)
{
    if (std::isnan(v))
        return "NAN";
    return numberText(v, 7); // a float's precision, no noise digits; C locale under any setlocale()
}

} // namespace

bool CommandHandler::answerFrame(Connection &conn, const RingEntry &entry, FrameData data)
{
    switch (data) {
    case FrameData::If: conn.send(entry.ifBlock); break;
    case FrameData::Spectrum: conn.send(entry.spectrumBlock); break;
    case FrameData::Targets: conn.send(entry.targetsLine); break;
    }
    return true;
}

ScpiError CommandHandler::startFetch(Connection &conn, const ProgramUnit &unit, FrameData data)
{
    if (auto e = protocol::expectCount(unit, 0, 1); e.failed())
        return e;
    Wait w;
    w.kind = Wait::Kind::Fetch;
    w.data = data;
    w.header = unit.header;
    w.newest = unit.params.empty();
    if (!w.newest) {
        if (auto e = readSeqParam(unit.params[0], w.afterSeq); e.failed())
            return e;
    }
    w.deadlineS = m_engine.nowS() + kFetchTimeoutS;
    conn.wait = w;
    resume(conn, m_engine.nowS());
    return {};
}

ScpiError CommandHandler::startMeasure(Connection &conn, const ProgramUnit &unit, FrameData data)
{
    if (auto e = protocol::expectCount(unit, 0); e.failed())
        return e;
    Wait w;
    w.kind = Wait::Kind::Measure;
    w.data = data;
    w.header = unit.header;
    w.ticket = m_engine.requestMeasurement();
    // One acquisition takes at most ~20 ms of capture plus pacing; be generous on a busy machine.
    w.deadlineS = m_engine.nowS() + 5.0;
    conn.wait = w;
    resume(conn, m_engine.nowS());
    return {};
}

// Parks the connection until `job` ran on the task worker; its error, if any, then enters the
// queue before any later unit of this connection runs.
ScpiError CommandHandler::startTask(Connection &conn, const ProgramUnit &unit, TaskWorker::Job job)
{
    if (!m_shared.tasks)
        return job();
    Wait w;
    w.kind = Wait::Kind::Task;
    w.header = unit.header;
    w.deadlineS = std::numeric_limits<double>::infinity(); // a job always finishes
    w.task = m_shared.tasks->submit(std::move(job));
    conn.wait = w;
    resume(conn, m_engine.nowS());
    return {};
}

bool CommandHandler::resume(Connection &conn, double nowS)
{
    Wait &w = conn.wait;
    RingEntry entry;
    switch (w.kind) {
    case Wait::Kind::None:
        return true;
    case Wait::Kind::Opc:
    case Wait::Kind::Wai:
        if (nowS < w.deadlineS)
            return false;
        if (w.kind == Wait::Kind::Opc)
            conn.sendLine("1");
        break;
    case Wait::Kind::Fetch: {
        bool found = w.newest ? m_engine.ring().newest(entry) : m_engine.ring().after(w.afterSeq, entry);
        if (found) {
            answerFrame(conn, entry, w.data);
            if (!w.newest) {
                conn.reader = true;
                conn.readSeq = std::max(conn.readSeq, entry.seq);
                conn.lastReadS = nowS;
            }
            break;
        }
        if (nowS < w.deadlineS)
            return false;
        conn.errors.push(DataStale, std::string(protocol::standardMessage(DataStale)) + "; " +
                                        (w.newest ? std::string("no frame held") : "no frame after seq " + std::to_string(w.afterSeq)) +
                                        " within 2 s; is continuous acquisition on (INITiate:CONTinuous ON)?");
        break;
    }
    case Wait::Kind::Task:
        if (!w.task->done.load(std::memory_order_acquire))
            return false;
        if (w.parsed) {
            conn.units = std::move(*w.parsed);
            conn.unitIndex = 0;
        }
        if (w.task->error.failed())
            conn.errors.push(w.task->error);
        break;
    case Wait::Kind::Measure:
        if (m_engine.ring().bySeq(w.ticket, entry)) {
            answerFrame(conn, entry, w.data);
            break;
        }
        if (nowS < w.deadlineS)
            return false;
        conn.errors.push(DataStale, std::string(protocol::standardMessage(DataStale)) + "; " + w.header + " got no acquisition in time" +
                                        (m_engine.lastError().empty() ? "" : ": " + m_engine.lastError()));
        break;
    }
    w = {};
    return true;
}

void CommandHandler::addMeasurement()
{
    auto measure = [this](FrameData d) { return [this, d](Connection &c, const ProgramUnit &u) { return startMeasure(c, u, d); }; };
    auto fetch = [this](FrameData d) { return [this, d](Connection &c, const ProgramUnit &u) { return startFetch(c, u, d); }; };
    add("MEASure:IF", measure(FrameData::If), nullptr);
    add("MEASure:SPECtrum", measure(FrameData::Spectrum), nullptr);
    add("MEASure:TARGets", measure(FrameData::Targets), nullptr);
    add("FETCh:IF", fetch(FrameData::If), nullptr);
    add("FETCh:SPECtrum", fetch(FrameData::Spectrum), nullptr);
    add("FETCh:TARGets", fetch(FrameData::Targets), nullptr);
    add("INITiate:CONTinuous", [this](Connection &c, const ProgramUnit &u) {
            if (auto e = protocol::expectCount(u, 0); e.failed())
                return e;
            c.sendLine(m_engine.continuous() ? "1" : "0");
            return ScpiError{};
        }, [this](Connection &, const ProgramUnit &u) {
            if (auto e = protocol::expectCount(u, 1); e.failed())
                return e;
            bool on = false;
            if (auto e = protocol::readBoolean(u.params[0], "INIT:CONT", on); e.failed())
                return e;
            m_engine.setContinuous(on);
            return ScpiError{};
        }, Guard::Acquisition); // acquisition control is the lock holder's (protocol.md, Access)
    add("POSE", [this](Connection &c, const ProgramUnit &u) {
            if (auto e = protocol::expectCount(u, 0); e.failed())
                return e;
            Pose p = m_engine.pose();
            c.sendLine(formatPoseValue(p.x) + "," + formatPoseValue(p.y) + "," + formatPoseValue(p.z) + "," + formatPoseValue(p.headingDeg));
            return ScpiError{};
        }, [this](Connection &, const ProgramUnit &u) {
            std::vector<double> v;
            if (auto e = readNumbers(u, {"x", "y", "z", "heading_deg"}, v); e.failed())
                return e;
            for (double x : v) {
                if (std::fabs(x) > 1.0e7)
                    return ScpiError{DataOutOfRange, "POSE values must lie within +-1e7 (metres, degrees)"};
            }
            Pose p;
            p.x = static_cast<float>(v[0]);
            p.y = static_cast<float>(v[1]);
            p.z = static_cast<float>(v[2]);
            p.headingDeg = static_cast<float>(v[3]);
            m_engine.setPose(p);
            return ScpiError{};
        });
    add("POSE:AGE", [this](Connection &c, const ProgramUnit &u) {
            if (auto e = protocol::expectCount(u, 0); e.failed())
                return e;
            const std::optional<double> age = m_engine.poseAgeS();
            c.sendLine(age ? formatText("%.3f", *age) : std::string("NAN")); // seconds, to the millisecond
            return ScpiError{};
        }, nullptr);
}

ScpiError CommandHandler::needMotion() const
{
    if (m_engine.backend().hasMotion())
        return {};
    return {HardwareMissing, "backend " + m_engine.backend().model() + " has no pan-tilt unit, sweeper or linear stage"};
}

ScpiError CommandHandler::needSimulation() const
{
    if (m_engine.backend().simulation())
        return {};
    return {HardwareMissing, "SIMulation commands need the sim backend (lambda-radard --backend sim); this is " + m_engine.backend().model()};
}

ScpiError CommandHandler::moveAxis(const ProgramUnit &unit, int axis, const char *name)
{
    if (auto e = needMotion(); e.failed())
        return e;
    if (auto e = protocol::expectCount(unit, 1); e.failed())
        return e;
    auto a = static_cast<MotionDevices::Axis>(axis);
    double lo = 0, hi = 0, v = 0;
    m_engine.motion().limits(a, lo, hi);
    if (auto e = protocol::readNumber(unit.params[0], name, {lo, hi, 0.0}, v); e.failed())
        return e;
    m_engine.motion().moveTo(a, v, m_engine.deviceNowS());
    return {};
}

void CommandHandler::addMotion()
{
    struct AxisHeader {
        const char *pattern;
        const char *name;
        MotionDevices::Axis axis;
    };
    for (AxisHeader h : {AxisHeader{"PTU:PAN", "PTU:PAN", MotionDevices::Axis::Pan}, AxisHeader{"PTU:TILT", "PTU:TILT", MotionDevices::Axis::Tilt},
                         AxisHeader{"SWEeper:ANGLe", "SWE:ANGL", MotionDevices::Axis::Sweeper},
                         AxisHeader{"STAGe:POSition", "STAG:POS", MotionDevices::Axis::Stage}}) {
        add(h.pattern, [this, h](Connection &c, const ProgramUnit &u) {
                if (auto e = needMotion(); e.failed())
                    return e;
                if (auto e = protocol::expectCount(u, 0); e.failed())
                    return e;
                c.sendLine(protocol::formatNumber(m_engine.motion().target(h.axis)));
                return ScpiError{};
            }, [this, h](Connection &, const ProgramUnit &u) { return moveAxis(u, static_cast<int>(h.axis), h.name); }, Guard::Motion);
    }
    add("SWEeper:SCAN", [this](Connection &c, const ProgramUnit &u) {
            if (auto e = needMotion(); e.failed())
                return e;
            if (auto e = protocol::expectCount(u, 0); e.failed())
                return e;
            c.sendLine(m_engine.motion().scanning() ? "1" : "0");
            return ScpiError{};
        }, [this](Connection &, const ProgramUnit &u) {
            if (auto e = needMotion(); e.failed())
                return e;
            if (u.params.size() == 1 && u.params[0].type == Parameter::Type::Token && equalsIgnoreCase(u.params[0].text, "OFF")) {
                m_engine.motion().stopScan(m_engine.deviceNowS());
                return ScpiError{};
            }
            if (auto e = protocol::expectCount(u, 2); e.failed())
                return ScpiError{e.code, e.detail + "; use SWE:SCAN <amplitude_deg>,<period_s> or SWE:SCAN OFF"};
            double amp = 0, period = 0;
            if (auto e = protocol::readNumber(u.params[0], "amplitude_deg", {0.0, 180.0, 45.0}, amp); e.failed())
                return e;
            if (auto e = protocol::readNumber(u.params[1], "period_s", {0.1, 3600.0, 6.0}, period); e.failed())
                return e;
            m_engine.motion().startScan(amp, period, m_engine.deviceNowS());
            return ScpiError{};
        }, Guard::Motion);
}

void CommandHandler::addSimulation()
{
    add("SIMulation:SCENe", [this](Connection &c, const ProgramUnit &u) {
            if (auto e = needSimulation(); e.failed())
                return e;
            if (auto e = protocol::expectCount(u, 0); e.failed())
                return e;
            std::string name = m_engine.backend().simulation()->sceneName();
            for (char &ch : name) {
                if (static_cast<unsigned char>(ch) < 0x20)
                    ch = '?'; // the answer is one line
            }
            c.sendLine(std::move(name));
            return ScpiError{};
        }, [this](Connection &c, ProgramUnit &u) {
            if (auto e = needSimulation(); e.failed())
                return e;
            if (auto e = protocol::expectCount(u, 1); e.failed())
                return e;
            if (u.params[0].type == Parameter::Type::Token)
                return ScpiError{DataTypeError, "SIM:SCEN takes the scene JSON as a block #<d><len><json> or a quoted string"};
            // Parsing and building up to 4 MiB of scene takes far too long for the network thread;
            // even copying it would take tens of ms (fresh pages): it is moved to the task worker.
            auto text = std::make_shared<const std::string>(std::move(u.params[0].text));
            SimulationControl *sim = m_engine.backend().simulation();
            return startTask(c, u, [sim, text] {
                std::string error;
                try {
                    if (!sim->setSceneText(*text, error))
                        return ScpiError{IllegalParameterValue, "scene refused: " + error};
                } catch (const std::exception &e) { // the parser reports its errors; this is the last line
                    return ScpiError{IllegalParameterValue, std::string("scene refused: ") + e.what()};
                }
                return ScpiError{};
            });
        }, Guard::Simulation);
    add("SIMulation:SENSor", [this](Connection &c, const ProgramUnit &u) {
            if (auto e = needSimulation(); e.failed())
                return e;
            if (auto e = protocol::expectCount(u, 0); e.failed())
                return e;
            // ext: where the sensor stands, so a client can place it relative to its start.
            const auto s = m_engine.backend().simulation()->sensor();
            c.sendLine(s ? shortestText((*s)[0]) + "," + shortestText((*s)[1]) + "," + shortestText((*s)[2]) + "," +
                               shortestText((*s)[3])
                         : std::string("NAN,NAN,NAN,NAN"));
            return ScpiError{};
        }, [this](Connection &, const ProgramUnit &u) {
            if (auto e = needSimulation(); e.failed())
                return e;
            std::vector<double> v;
            if (auto e = readNumbers(u, {"x", "y", "z", "heading_deg"}, v); e.failed())
                return e;
            for (double x : v) {
                if (std::fabs(x) > 1.0e6)
                    return ScpiError{DataOutOfRange, "SIM:SENS values must lie within +-1e6 (metres, degrees)"};
            }
            m_engine.backend().simulation()->setSensor(v[0], v[1], v[2], v[3]);
            return ScpiError{};
        }, Guard::Simulation);
    add("SIMulation:SAMPle", nullptr, [this](Connection &, const ProgramUnit &u) {
            if (auto e = needSimulation(); e.failed())
                return e;
            if (auto e = protocol::expectCount(u, 1); e.failed())
                return e;
            const Parameter &p = u.params[0];
            if (p.type == Parameter::Type::Block)
                return ScpiError{DataTypeError, "SIM:SAMP takes a material name or NONE"};
            std::optional<std::string> material;
            if (!(p.type == Parameter::Type::Token && equalsIgnoreCase(p.text, "NONE")))
                material = p.text;
            std::string error;
            if (!m_engine.backend().simulation()->setSample(material, error))
                return ScpiError{IllegalParameterValue, error};
            return ScpiError{};
        }, Guard::Simulation);
    add("SIMulation:DRIVe", [this](Connection &c, const ProgramUnit &u) {
            if (auto e = needSimulation(); e.failed())
                return e;
            if (auto e = protocol::expectCount(u, 0); e.failed())
                return e;
            c.sendLine(m_engine.backend().simulation()->drive() ? "1" : "0");
            return ScpiError{};
        }, [this](Connection &, const ProgramUnit &u) {
            if (auto e = needSimulation(); e.failed())
                return e;
            if (auto e = protocol::expectCount(u, 1); e.failed())
                return e;
            bool on = false;
            if (auto e = protocol::readBoolean(u.params[0], "SIM:DRIV", on); e.failed())
                return e;
            std::string error;
            if (!m_engine.backend().simulation()->setDrive(on, m_engine.deviceNowS(), error))
                return ScpiError{SettingsConflict, error};
            return ScpiError{};
        }, Guard::Simulation);
    add("SIMulation:SEED", nullptr, [this](Connection &, const ProgramUnit &u) {
            if (auto e = needSimulation(); e.failed())
                return e;
            if (auto e = protocol::expectCount(u, 1); e.failed())
                return e;
            std::uint64_t seed = 0;
            if (auto e = protocol::readUnsigned64(u.params[0], "SIM:SEED", seed); e.failed())
                return e;
            m_engine.backend().simulation()->setSeed(seed);
            return ScpiError{};
        }, Guard::Simulation);
}

} // namespace radar::server
