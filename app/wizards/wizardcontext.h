#pragma once
// What the pages of one characterization wizard share: the procedure, the client and its
// device API and Instrument, the check's findings, the parameters, the runner and the run's
// recording.

#include "checkmodel.h"
#include "parametersmodel.h"
#include "procedurekind.h"
#include "procedurerunner.h"
#include "reportsummary.h"
#include "runrecording.h"

#include "qtinstrument.h"
#include "radarclient.h"
#include "radardevices.h"

#include "radarconfig.h"

#include <QByteArray>
#include <QPointer>
#include <QString>

#include <memory>
#include <optional>

namespace radar::wizards {

class WizardContext {
public:
    WizardContext(ProcedureKind kind, client::RadarClient *client, bool builtInSimulator);
    ~WizardContext();

    ProcedureKind kind;
    QPointer<client::RadarClient> client;
    std::unique_ptr<client::RadarDevices> devices;
    std::unique_ptr<client::QtInstrument> instrument;
    bool builtInSimulator = false;
    // Load the procedure's scene into the simulator and let it do the hand steps.
    bool useSimulatorScene = false;
    bool automatic = false;        // --characterize: the wizard goes through by itself
    ParametersModel parameters;
    CheckInputs check;
    RadarConfig config;            // the server's, from the check
    std::optional<TargetCheck> target;
    std::unique_ptr<ProcedureRunner> runner;
    std::unique_ptr<RunRecording> recording = std::make_unique<RunRecording>();
    QString recordingFolder;

    // ":/scenes/beam-roof.json" and its text.
    QString sceneResource() const;
    QByteArray sceneJson() const;
    // The scene's first reflector (or wall) straight ahead of its sensor: the true target
    // distance on the simulator. nullopt when the scene says none.
    std::optional<double> sceneTargetDistance() const;
    // The material of the scene's first wall (visibility's surface); empty when none.
    QString sceneMaterial() const;
    double framePeriodS() const;
    AnyReport report() const;      // of the steps measured so far (the runner's procedure)
    QString serverIdentity() const;
};

} // namespace radar::wizards
