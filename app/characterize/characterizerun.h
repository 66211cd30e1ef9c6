#pragma once
// One radar-characterize run against a server: connect, check what the options need of it
// (--auto needs the simulator, the samples must exist there), hold the lock, apply --config,
// record, drive the procedure's state machine to its end and write the report.

#include "characterizeoptions.h"
#include "procedure.h"
#include "runrecorder.h"
#include "syncclient.h"
#include "syncdevices.h"

#include <memory>
#include <string>

namespace radar::characterize {

struct RunOutcome {
    int code = 0;          // the exit status: 0, 1 (runtime failure) or 2 (bad usage)
    std::string message;   // one sentence unless code is 0
};

class CharacterizeRun {
public:
    explicit CharacterizeRun(const CharacterizeOptions &options) : m_o(options) {}
    RunOutcome execute();

private:
    RunOutcome prepare();
    RunOutcome checkSamples();
    RunOutcome runProcedure();
    std::unique_ptr<characterization::Procedure> makeProcedure(characterization::Instrument &instrument) const;
    RunOutcome failed(const std::string &reason) const;
    void restore();

    const CharacterizeOptions &m_o;
    client::SyncClient m_client;
    client::SyncDevices m_devices{m_client};
    client::DevicePresence m_presence;
    client::SensorPlacement m_startSensor;
    bool m_haveStartSensor = false;
    RunRecorder m_recorder;
    std::string m_recordingPath;
    int m_stepsDone = 0;
};

} // namespace radar::characterize
