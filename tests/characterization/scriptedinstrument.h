#pragma once
// An Instrument for the procedures' tests, without a server: it logs every request, answers
// each from a script (by default: moves done, frames made by `spectrum` for where the devices
// point), can hold each answer Pending for a few polls (an asynchronous host), and can lose the
// connection at a chosen request.

#include "instrument.h"
#include "procedureobserver.h"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace radar::characterization::test {

// Where the scripted devices are when a frame is made.
struct DeviceState {
    double panDeg = 0, tiltDeg = 0, stageM = 0;
    double x = 0, y = 0, z = 1.3, headingDeg = 0;
    std::string sample = "NONE";
};

class ScriptedInstrument : public Instrument {
public:
    ScriptedInstrument();

    void begin(const Request &request) override;
    Reply::Status poll(Reply &reply) override;
    void cancel() override { ++cancels; m_pending = false; }

    InstrumentInfo info;
    DeviceState devices;
    // Spectrum dB per bin for the devices' state; default: a flat -70 dB.
    std::function<std::vector<float>(const DeviceState &)> spectrum;
    // Answer for a request (by its position in the log, 0-based) instead of the default one.
    std::map<int, Reply> overrides;
    int pendingPolls = 0;    // polls answered Pending before each answer
    int loseAt = -1;         // request index answered Lost ("connection reset by peer")
    std::vector<Request> log;
    int cancels = 0;
    std::uint64_t seq = 0;
    std::map<std::uint64_t, Frame> recorded;  // every frame handed out, by seq (the "recording")

private:
    Reply answer(const Request &r);
    bool m_pending = false;
    int m_polls = 0;
    Reply m_reply;
};

// Keeps what a host would: the annotations (for the recording) and the events.
class RecordingObserver : public ProcedureObserver {
public:
    void stateChanged(ProcedureState s) override { states.push_back(s); }
    void stepStarted(const StepInfo &s) override { started.push_back(s.description); }
    void stepFinished(const StepInfo &s) override { finished.push_back(s.index); }
    void progress(int done, int total) override { lastDone = done, lastTotal = total; }
    void annotate(const std::string &text, std::int64_t) override { annotations.push_back(text); }
    void failed(const std::string &reason) override { failures.push_back(reason); }

    std::vector<ProcedureState> states;
    std::vector<std::string> started;
    std::vector<int> finished;
    std::vector<std::string> annotations;
    std::vector<std::string> failures;
    int lastDone = 0, lastTotal = 0;
};

// A spectrum with one target: `levelDb` at `bin`, a -70 dB floor.
std::vector<float> targetSpectrum(int bins, int bin, double levelDb);

} // namespace radar::characterization::test
