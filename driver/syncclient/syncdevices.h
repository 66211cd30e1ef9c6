#pragma once
// The typed, awaitable device API of the synchronous client: move the pan-tilt unit or the
// linear stage and wait until it is there, place the simulator's sensor and sample, ask which
// devices the server has, and collect N consecutive frames taken after all of that took effect.
// The command-line tools (radar-characterize) use this instead of SCPI strings of their own.
//
// Every call returns false with one sentence in `error` when it failed; a call that found the
// connection out of step (an answer that never came) closes it, so a lost connection is never
// mistaken for a slow device.

#include "syncclient.h"

#include "frame.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace radar::client {

// What the server has, from *IDN? and from whether each device's query answers -241.
struct DevicePresence {
    std::string idn;        // the *IDN? answer
    std::string model;      // its second field, e.g. "Lambda-SIM"
    bool panTilt = false;   // PTU:PAN / PTU:TILT
    bool stage = false;     // STAGe:POSition
    bool sweeper = false;   // SWEeper:ANGLe
    bool simulation = false; // SIMulation:* (the sim backend)
};

// A sensor placement for SIMulation:SENSor: metres and degrees in the scene's frame.
struct SensorPlacement {
    double x = 0, y = 0, z = 0, headingDeg = 0;
};

class SyncDevices {
public:
    // The client must stay alive and connected as long as this object is used.
    explicit SyncDevices(SyncClient &client) : m_client(client) {}

    bool authenticate(const std::string &token, std::string &error);
    bool presence(DevicePresence &out, std::string &error);
    // Exclusive control for the run (SYSTem:LOCK:REQuest?); false when another client holds it.
    bool requestLock(std::string &error);
    void releaseLock();

    // Moves both axes at once and waits (*OPC?) until the unit has stopped, then checks that the
    // angles stamped on a fresh frame are the ones asked for. timeoutMs bounds the whole wait.
    bool movePanTilt(double panDeg, double tiltDeg, std::string &error, int timeoutMs = 30000);
    bool moveStage(double positionM, std::string &error, int timeoutMs = 30000);
    bool stagePosition(double &positionM, std::string &error);
    bool panTilt(double &panDeg, double &tiltDeg, std::string &error);

    // The simulator's hand steps. An unknown material is refused by the server with the reason.
    bool setSample(const std::optional<std::string> &material, std::string &error);
    bool placeSensor(const SensorPlacement &placement, std::string &error);
    // Where the simulator's sensor stands now (SIM:SENS?, an extension); false on other backends.
    bool sensorPlacement(SensorPlacement &placement, std::string &error);
    bool setSeed(std::uint64_t seed, std::string &error);
    bool sceneName(std::string &name, std::string &error);

    // The configuration: a CONFigure:ALL JSON object applied as one change, and the JSON texts
    // of the current (configId < 0) or an earlier configuration.
    bool applyConfig(const std::string &json, std::string &error);
    bool configJson(std::int64_t configId, std::string &json, std::string &error);
    bool derivedJson(std::int64_t configId, std::string &json, std::string &error);

    // Switches continuous acquisition on (remembering whether it was) for collect().
    bool startAcquisition(std::string &error);
    // Puts continuous acquisition back the way startAcquisition() found it.
    void restoreAcquisition();

    // n consecutive frames of `kind` (If or Spectrum), every one acquired after all earlier
    // commands of this client took effect (a fresh measurement marks where they start). A
    // frame the server's ring dropped before it was fetched leaves a gap in seq and is not
    // replaced: the caller sees it in the seqs. Needs startAcquisition() first.
    bool collect(FrameKind kind, int n, std::vector<Frame> &frames, std::string &error);

    SyncClient &client() { return m_client; }

private:
    bool awaitMotion(int timeoutMs, const std::string &what, std::string &error);
    bool answersQuery(const std::string &query, bool &present, std::string &error);

    SyncClient &m_client;
    bool m_wasContinuous = false;
    bool m_started = false;
};

} // namespace radar::client
