#include "syncdevices.h"

#include "numbertext.h"

#include <cmath>
#include <cstdlib>

namespace radar::client {

namespace {

// The code of a `<code>,"<message>"` error line; 0 when the text is not one.
int errorCode(const std::string &error)
{
    char *end = nullptr;
    const long code = std::strtol(error.c_str(), &end, 10);
    return end != error.c_str() && *end == ',' ? static_cast<int>(code) : 0;
}

constexpr int kHardwareMissing = -241;

// Angles on the frame header are float32: a target given in double is met within this.
constexpr double kAngleToleranceDeg = 0.01;

// How many fresh frames movePanTilt() looks at for the arrival: the frame after *OPC? may have
// started a few microseconds before the motion ended (its time is taken before its seq).
constexpr int kArrivalFrames = 4;

std::string quoted(const std::string &text, char quote)
{
    std::string out(1, quote);
    for (char c : text) {
        out += c;
        if (c == quote)
            out += c; // SCPI doubles the quote inside a string
    }
    return out + quote;
}

} // namespace

bool SyncDevices::authenticate(const std::string &token, std::string &error)
{
    if (m_client.command("SYST:AUTH " + quoted(token, '"'), error))
        return true;
    error = "the server refused the token: " + error;
    return false;
}

bool SyncDevices::answersQuery(const std::string &query, bool &present, std::string &error)
{
    std::string answer;
    if (m_client.query(query, answer, error)) {
        present = true;
        return true;
    }
    if (errorCode(error) == kHardwareMissing) {
        present = false;
        error.clear();
        return true;
    }
    return false;
}

bool SyncDevices::presence(DevicePresence &out, std::string &error)
{
    out = {};
    if (!m_client.query("*IDN?", out.idn, error))
        return false;
    const auto first = out.idn.find(',');
    const auto second = first == std::string::npos ? first : out.idn.find(',', first + 1);
    if (first != std::string::npos)
        out.model = out.idn.substr(first + 1, second == std::string::npos ? second : second - first - 1);
    return answersQuery("PTU:PAN?", out.panTilt, error) && answersQuery("STAG:POS?", out.stage, error) &&
           answersQuery("SWE:ANGL?", out.sweeper, error) && answersQuery("SIM:SCEN?", out.simulation, error);
}

bool SyncDevices::requestLock(std::string &error)
{
    std::string answer;
    if (!m_client.query("SYST:LOCK:REQ?", answer, error))
        return false;
    if (answer == "1")
        return true;
    error = "another client holds the server's lock (SYSTem:LOCK); close it or wait until it lets go";
    return false;
}

void SyncDevices::releaseLock()
{
    std::string ignored;
    if (m_client.isConnected())
        m_client.command("SYST:LOCK:REL", ignored);
}

// *OPC? answers once every commanded move has finished; a unit that takes longer than the
// caller allows leaves that answer outstanding, so the connection is closed (out of step).
bool SyncDevices::awaitMotion(int timeoutMs, const std::string &what, std::string &error)
{
    const int saved = m_client.timeoutMs();
    m_client.setTimeoutMs(timeoutMs);
    std::string answer;
    const bool ok = m_client.query("*OPC?", answer, error);
    m_client.setTimeoutMs(saved);
    if (ok && answer == "1")
        return true;
    if (ok)
        error = "unexpected answer '" + answer.substr(0, 40) + "' to *OPC?";
    const bool timedOut = error.find("timed out") != std::string::npos;
    if (timedOut)
        m_client.close();
    error = what + (timedOut ? " did not finish within " + numberText(timeoutMs / 1000.0) + " s" : ": " + error);
    return false;
}

bool SyncDevices::movePanTilt(double panDeg, double tiltDeg, std::string &error, int timeoutMs)
{
    const std::string what = "the pan-tilt unit's move to pan " + numberText(panDeg) + " deg, tilt " + numberText(tiltDeg) + " deg";
    if (!m_client.command("PTU:PAN " + shortestText(panDeg), error) || !m_client.command("PTU:TILT " + shortestText(tiltDeg), error)) {
        error = what + " was refused: " + error;
        return false;
    }
    if (!awaitMotion(timeoutMs, what, error))
        return false;
    Frame f;
    for (int i = 0; i < kArrivalFrames; ++i) {
        if (!m_client.queryFrame("MEAS:IF?", f, error)) {
            error = what + " could not be checked on a frame: " + error;
            return false;
        }
        if (std::fabs(f.panDeg - panDeg) <= kAngleToleranceDeg && std::fabs(f.tiltDeg - tiltDeg) <= kAngleToleranceDeg)
            return true;
    }
    error = what + " ended at pan " + numberText(f.panDeg) + " deg, tilt " + numberText(f.tiltDeg) + " deg (frame seq " +
            std::to_string(f.seq) + ")";
    return false;
}

bool SyncDevices::moveStage(double positionM, std::string &error, int timeoutMs)
{
    const std::string what = "the linear stage's move to " + numberText(positionM) + " m";
    if (!m_client.command("STAG:POS " + shortestText(positionM), error)) {
        error = what + " was refused: " + error;
        return false;
    }
    return awaitMotion(timeoutMs, what, error);
}

bool SyncDevices::stagePosition(double &positionM, std::string &error)
{
    std::string answer;
    if (!m_client.query("STAG:POS?", answer, error))
        return false;
    if (parseNumber(answer, positionM))
        return true;
    error = "STAG:POS? answered '" + answer.substr(0, 40) + "', not a number";
    return false;
}

bool SyncDevices::panTilt(double &panDeg, double &tiltDeg, std::string &error)
{
    std::string pan, tilt;
    if (!m_client.query("PTU:PAN?", pan, error) || !m_client.query("PTU:TILT?", tilt, error))
        return false;
    if (parseNumber(pan, panDeg) && parseNumber(tilt, tiltDeg))
        return true;
    error = "PTU:PAN? / PTU:TILT? answered '" + pan.substr(0, 40) + "' / '" + tilt.substr(0, 40) + "', not numbers";
    return false;
}

bool SyncDevices::setSample(const std::optional<std::string> &material, std::string &error)
{
    if (m_client.command("SIM:SAMP " + (material ? quoted(*material, '"') : std::string("NONE")), error))
        return true;
    error = "the simulator refused the sample " + (material ? "'" + *material + "'" : std::string("NONE")) + ": " + error;
    return false;
}

bool SyncDevices::placeSensor(const SensorPlacement &p, std::string &error)
{
    const std::string line = "SIM:SENS " + shortestText(p.x) + "," + shortestText(p.y) + "," + shortestText(p.z) + "," +
                             shortestText(p.headingDeg);
    if (m_client.command(line, error))
        return true;
    error = "the simulator refused the sensor placement (" + line.substr(9) + "): " + error;
    return false;
}

bool SyncDevices::sensorPlacement(SensorPlacement &p, std::string &error)
{
    std::string answer;
    if (!m_client.query("SIM:SENS?", answer, error))
        return false;
    double v[4] = {0, 0, 0, 0};
    std::size_t start = 0;
    for (int i = 0; i < 4; ++i) {
        const auto comma = answer.find(',', start);
        if ((comma == std::string::npos) != (i == 3) || !parseNumber(answer.substr(start, comma - start), v[i])) {
            error = "SIM:SENS? answered '" + answer.substr(0, 60) + "', not four numbers x,y,z,heading";
            return false;
        }
        start = comma + 1;
    }
    p = {v[0], v[1], v[2], v[3]};
    return true;
}

bool SyncDevices::setSeed(std::uint64_t seed, std::string &error)
{
    return m_client.command("SIM:SEED " + std::to_string(seed), error);
}

bool SyncDevices::sceneName(std::string &name, std::string &error)
{
    return m_client.query("SIM:SCEN?", name, error);
}

bool SyncDevices::applyConfig(const std::string &json, std::string &error)
{
    if (m_client.command("CONF:ALL " + quoted(json, '\''), error))
        return true;
    error = "the server refused the configuration: " + error;
    return false;
}

bool SyncDevices::configJson(std::int64_t configId, std::string &json, std::string &error)
{
    return m_client.query(configId < 0 ? std::string("CONF:ALL?") : "CONF:ALL? " + std::to_string(configId), json, error);
}

bool SyncDevices::derivedJson(std::int64_t configId, std::string &json, std::string &error)
{
    return m_client.query(configId < 0 ? std::string("CONF:DER?") : "CONF:DER? " + std::to_string(configId), json, error);
}

bool SyncDevices::startAcquisition(std::string &error)
{
    if (m_started)
        return true;
    std::string answer;
    if (!m_client.query("INIT:CONT?", answer, error))
        return false;
    m_wasContinuous = answer == "1";
    if (!m_wasContinuous && !m_client.command("INIT:CONT ON", error))
        return false;
    m_started = true;
    return true;
}

void SyncDevices::restoreAcquisition()
{
    std::string ignored;
    if (m_started && !m_wasContinuous && m_client.isConnected())
        m_client.command("INIT:CONT OFF", ignored);
    m_started = false;
}

// The measurement query's ticket is the next acquisition to start, which takes up every earlier
// command (simulator settings at its start, motion finished before *OPC? answered); the frames
// fetched after it follow it in the ring.
bool SyncDevices::collect(FrameKind kind, int n, std::vector<Frame> &frames, std::string &error)
{
    frames.clear();
    if (n <= 0) {
        error = "collect needs a frame count of at least 1, got " + std::to_string(n);
        return false;
    }
    if (!startAcquisition(error))
        return false;
    const bool spectrum = kind == FrameKind::Spectrum;
    Frame f;
    if (!m_client.queryFrame(spectrum ? "MEAS:SPEC?" : "MEAS:IF?", f, error))
        return false;
    frames.reserve(static_cast<std::size_t>(n));
    frames.push_back(std::move(f));
    const std::string fetch = spectrum ? "FETC:SPEC? " : "FETC:IF? ";
    while (static_cast<int>(frames.size()) < n) {
        if (!m_client.queryFrame(fetch + std::to_string(frames.back().seq), f, error))
            return false;
        frames.push_back(std::move(f));
    }
    return true;
}

} // namespace radar::client
