#include "characterizerun.h"

#include "beamprocedure.h"
#include "handprompt.h"
#include "materialsprocedure.h"
#include "rangeprocedure.h"
#include "recordedrun.h"
#include "reportfiles.h"
#include "runobserver.h"
#include "stopsignal.h"
#include "syncinstrument.h"
#include "tokenfile.h"
#include "visibilityprocedure.h"

#include "radar/version.h"

#include <nlohmann/json.hpp>


namespace radar::characterize {

namespace {

std::string builtinList()
{
    std::string all;
    for (const auto &s : characterization::builtinSamples())
        all += (all.empty() ? "" : ", ") + s;
    return all;
}

} // namespace

RunOutcome CharacterizeRun::failed(const std::string &reason) const
{
    return {1, reason};
}

// Connects and checks everything the options ask of the server before anything moves.
RunOutcome CharacterizeRun::prepare()
{
    std::string error;
    if (!m_client.connect(m_o.connect, 5000, error))
        return failed(error);
    if (!m_o.tokenFile.empty()) {
        std::string token;
        if (!cli::readTokenFile(m_o.tokenFile, token, error) || !m_devices.authenticate(token, error))
            return failed(error);
    }
    if (!m_devices.presence(m_presence, error))
        return failed("the server at " + m_o.connect + " did not answer as a radar server: " + error);
    if (m_o.autoSteps && !m_presence.simulation)
        return {2, "--auto does the hand steps with the simulator, but " + m_o.connect + " is " +
                       (m_presence.model.empty() ? m_presence.idn : m_presence.model) +
                       "; run without --auto and do the steps by hand"};
    if (!m_devices.requestLock(error))
        return failed(error);
    if (!m_o.configText.empty() && !m_devices.applyConfig(m_o.configText, error))
        return failed("--config " + m_o.configPath + ": " + error);
    if (m_o.autoSteps) {
        m_haveStartSensor = m_devices.sensorPlacement(m_startSensor, error);
        if (m_o.procedure == "materials")
            return checkSamples();
    }
    return {};
}

// With --auto every sample must be a material the simulator knows: a usage error, found
// before the run rather than half way through it.
RunOutcome CharacterizeRun::checkSamples()
{
    std::string error;
    for (const std::string &name : m_o.materials.samples) {
        if (!m_devices.setSample(name, error)) {
            if (!m_client.isConnected())
                return failed(error);
            return {2, "--samples: the simulator has no material '" + name + "' (built in: " + builtinList() +
                           "; a scene may add more)"};
        }
    }
    if (!m_devices.setSample(std::nullopt, error))
        return failed(error);
    return {};
}

std::unique_ptr<characterization::Procedure> CharacterizeRun::makeProcedure(characterization::Instrument &instrument) const
{
    using namespace characterization;
    if (m_o.procedure == "beam")
        return std::make_unique<BeamProcedure>(instrument, m_o.beam);
    if (m_o.procedure == "range")
        return std::make_unique<RangeProcedure>(instrument, m_o.range);
    if (m_o.procedure == "materials")
        return std::make_unique<MaterialsProcedure>(instrument, m_o.materials);
    return std::make_unique<VisibilityProcedure>(instrument, m_o.visibility);
}

RunOutcome CharacterizeRun::runProcedure()
{
    std::string error;
    recording::SessionInfo session;
    session.idn = m_presence.idn;
    session.source = "tcp://" + m_o.connect;
    session.softwareVersion = std::string("radar-characterize ") + radar::kVersion;
    std::string scene;
    if (m_presence.simulation && m_devices.sceneName(scene, error))
        session.sceneJson = nlohmann::json{{"name", scene}}.dump();
    if (!m_recorder.create(m_recordingPath, session, error))
        return failed(error);

    HandPrompt hand(stdin, stderr);
    SyncInstrument instrument(m_devices, m_recorder, hand, m_o.autoSteps);
    RunObserver observer(m_recorder, stderr, m_o.quiet);
    auto procedure = makeProcedure(instrument);
    procedure->setObserver(&observer);
    procedure->start();
    while (!procedure->finished()) {
        procedure->step();
        if (!observer.recordError().empty() || cli::stopRequested())
            procedure->abort();
    }
    observer.finishLine();
    m_stepsDone = procedure->stepsDone();
    if (!observer.recordError().empty())
        return failed("recording stopped: " + observer.recordError());
    if (cli::stopRequested())
        return failed("interrupted by a signal (SIGINT or SIGTERM) after " + std::to_string(procedure->stepsDone()) + " of " +
                      std::to_string(procedure->stepCount()) + " steps");
    if (procedure->state() != characterization::ProcedureState::Done)
        return failed(procedure->failureReason().empty() ? std::string("the run was aborted") : procedure->failureReason());
    const auto report = procedure->reportJson(reportPathOf(m_recordingPath));
    if (!m_recorder.close(error))
        return failed(error);
    if (!writeReportFiles(m_o, report, procedure->csv(), error))
        return failed(error);
    return {};
}

// Leaves the simulator and the server as the run found them: sensor back at its start, no
// sample, acquisition as it was, the lock released.
void CharacterizeRun::restore()
{
    std::string ignored;
    if (!m_client.isConnected())
        return;
    if (m_o.autoSteps && m_presence.simulation) {
        if (m_haveStartSensor)
            m_devices.placeSensor(m_startSensor, ignored);
        m_devices.setSample(std::nullopt, ignored);
    }
    m_devices.restoreAcquisition();
    m_devices.releaseLock();
}

RunOutcome CharacterizeRun::execute()
{
    m_recordingPath = m_o.recording.empty() ? defaultRecordingPath(m_o.out) : m_o.recording;
    RunOutcome outcome = prepare();
    if (outcome.code == 0)
        outcome = runProcedure();
    restore();
    std::string error;
    const bool closed = m_recorder.close(error);
    if (outcome.code == 1 && !m_recorder.path().empty())
        outcome.message += "; " + m_recordingPath + " keeps the " + std::to_string(m_recorder.framesWritten()) +
                           " frames of the " + std::to_string(m_stepsDone) +
                           " steps measured (radar-characterize analyse --recording FILE reports them)";
    else if (outcome.code == 0 && !closed)
        outcome = failed(error);
    return outcome;
}

} // namespace radar::characterize
