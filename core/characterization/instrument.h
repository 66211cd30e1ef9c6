#pragma once
// The seam between a characterization procedure and the radar: what a procedure asks for
// (Request) and what the host answers (Reply). The procedures know nothing of widgets or the
// network; the CLI implements Instrument with the sync client, the GUI with the Qt client, the
// tests with scripted replies.
//
// How a host implements it:
//  - begin(request) starts carrying out one request. It may finish the work before returning
//    (the sync client blocks on *OPC? and the fetches) or only start it (the Qt client sends
//    the commands and returns at once).
//  - poll(reply) is called by the procedure's step() until it returns anything but Pending:
//    Done with the reply filled in, or a failure. Only one request is outstanding at a time.
//  - cancel() is called when the user aborts while a request is outstanding: stop waiting (a
//    hand-step prompt closes); a later poll() is not made.
// Failures are kept apart, because the procedures react differently:
//  - Refused: the device is there but will not do it (a stage move beyond its travel, -222,
//    -241 for one axis); the procedure may fall back (range: stage -> sensor placement -> hand).
//  - Cancelled: the user declined a hand step (stdin ended, the dialog's Cancel).
//  - Lost: the connection or the frame source is gone; the run fails with `reason`.
//  - Failed: any other error the server answered; the run fails with `reason`.
//
// Frames: a Collect request asks for `count` frames acquired after every earlier request has
// finished (the host skips frames taken while a device moved), in order, as SPECTRUM frames:
// kind Spectrum, spectrumDb filled (the core's dB spectrum, bin i at i * bin_m), the header
// (seq, tNs, configId, pan, tilt, pose) as the server sent it. A host that fetches IF frames
// processes them with the core chain of the run's configuration; those same IF frames are what
// it records, so `analyse` on the recording reproduces the spectra. Every collected frame's
// seq must be in the recording, since the step annotations name frames by seq.

#include "frame.h"
#include "radarconfig.h"

#include <optional>
#include <string>
#include <vector>

namespace radar::characterization {

// The devices a procedure may need, as the protocol names them.
enum class Device {
    PanTilt,       // PTU:PAN / PTU:TILT
    Stage,         // STAGe:POSition
    SimSample,     // SIMulation:SAMPle (simulator only)
    SimSensor,     // SIMulation:SENSor (simulator only)
};

// What the host knows about the radar before the run (the answer to a Probe request).
struct InstrumentInfo {
    std::string idn;            // the *IDN? answer
    std::string configJson;     // the CONFigure:ALL? answer, as text
    RadarConfig config;         // the same, parsed (configjson.h fromJsonText)
    bool hasPanTilt = false;
    bool hasStage = false;
    bool isSimulator = false;   // SIMulation:* available
    // Whether the host may use SIMulation:SAMPle / SIMulation:SENSor instead of asking a hand
    // (radar-characterize --auto, the wizard's "simulate the hand steps").
    bool autoHandSteps = false;
    double stageMinM = 0, stageMaxM = 0; // travel, when known (both 0: unknown, just try)
    Pose startPose;             // the sensor's pose when the run starts (frame header; NaN unknown)
    bool has(Device d) const;
};

struct Request {
    enum class Kind {
        Probe,        // fill Reply::info
        Collect,      // `count` frames
        MovePanTilt,  // PTU:PAN panDeg; PTU:TILT tiltDeg; wait for the motion (*OPC?)
        MoveStage,    // STAGe:POSition stageM; wait
        PlaceSensor,  // SIMulation:SENSor x,y,z,headingDeg
        SetSample,    // SIMulation:SAMPle sample ("NONE" removes it)
        HandStep,     // show `instruction`; the reply is Done when the person did it
    };
    Kind kind = Kind::Probe;
    int count = 0;
    double panDeg = 0, tiltDeg = 0;
    double stageM = 0;
    double x = 0, y = 0, z = 0, headingDeg = 0;
    std::string sample;
    std::string instruction;    // one sentence a student can follow (HandStep)
    // HandStep that may be answered with a number (range: "type the true distance"): what it is.
    std::string valuePrompt;
};

struct Reply {
    enum class Status { Pending, Done, Refused, Cancelled, Lost, Failed };
    Status status = Status::Pending;
    std::string reason;             // one sentence, for anything but Done
    InstrumentInfo info;            // Probe
    std::vector<Frame> frames;      // Collect
    std::optional<double> value;    // HandStep with valuePrompt: the number typed, if any
};

class Instrument {
public:
    virtual ~Instrument() = default;
    virtual void begin(const Request &request) = 0;
    // Pending while the request runs; otherwise the outcome, with `reply` filled in. Called
    // once more after the outcome is not required: the procedure moves on.
    virtual Reply::Status poll(Reply &reply) = 0;
    virtual void cancel() {}
};

// The request's kind as a word for messages and logs ("collect", "move pan-tilt", ...).
const char *toString(Request::Kind kind);

} // namespace radar::characterization
