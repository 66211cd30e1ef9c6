#pragma once
// The characterization procedures' Instrument (core/characterization/instrument.h) over the Qt
// client's device API, for the wizards: begin() sends the commands and returns at once, poll()
// says Pending until the answers or frames are in, and replyReady() tells the host to call the
// procedure's step() again. Collected IF frames are handed to a sink (the run's recording) and
// processed into the core's spectra by core's SpectrumPipeline (one IfProcessor per config_id),
// the same way `radar-characterize analyse` reads them back from the recording. Hand steps are answered by
// the host's UI through answerHandStep().

#include "instrument.h"
#include "radardevices.h"

#include "spectrumpipeline.h"

#include <QObject>
#include <QPointer>

#include <map>
#include <memory>
#include <optional>
#include <string>

namespace radar::client {

// Where the collected IF frames go before they are processed (the run's recording).
class CollectSink {
public:
    virtual ~CollectSink() = default;
    // False with `error` stops the run (the reply is Failed with that reason).
    virtual bool write(const Frame &ifFrame, const std::string &configJson, const std::string &derivedJson, std::string &error) = 0;
};

class QtInstrument : public QObject, public characterization::Instrument {
    Q_OBJECT
public:
    explicit QtInstrument(RadarDevices *devices, QObject *parent = nullptr);
    ~QtInstrument() override;

    // Whether SIMulation:SAMPle / SENSor may stand in for the hands (reported in the Probe).
    void setAutoHandSteps(bool on) { m_auto = on; }
    void setSink(CollectSink *sink) { m_sink = sink; }
    void setMoveTimeoutMs(int ms) { m_moveTimeoutMs = ms; }

    void begin(const characterization::Request &request) override;
    characterization::Reply::Status poll(characterization::Reply &reply) override;
    void cancel() override;

    // The person did the hand step (done) or declined it; `value` answers a valuePrompt.
    void answerHandStep(bool done, std::optional<double> value = std::nullopt);
    bool handStepOpen() const { return m_handOpen; }
    const characterization::Request &current() const { return m_request; }
    // The configuration texts met so far, by config_id (for the report and the recording).
    const std::string &configJson(std::uint32_t configId) const;

signals:
    // The outstanding request has its outcome: call Procedure::step().
    void replyReady();
    void handStepRequested(const QString &instruction, const QString &valuePrompt);
    void handStepClosed();
    // Frames of the Collect request in so far.
    void collectProgress(int done, int total);
    // The newest processed spectrum of a Collect, for a live preview.
    void spectrumCollected(const radar::Frame &spectrum);

private:
    using Reply = characterization::Reply;
    void done(Reply::Status status, const QString &reason = {});
    // A device call's failure as the procedures tell them apart (Lost / Refused / Failed).
    void failed(DeviceCall *call, bool refusable);
    DeviceCall *track(DeviceCall *call);
    void probe();
    void probeConfig();
    void probePose();
    void collect(int count);
    void processCollected();

    QPointer<RadarDevices> m_devices;
    CollectSink *m_sink = nullptr;
    bool m_auto = false;
    int m_moveTimeoutMs = 30000;
    characterization::Request m_request;
    Reply m_reply;
    QPointer<DeviceCall> m_call;
    bool m_handOpen = false;
    std::vector<Frame> m_collected;
    struct ConfigTexts {
        std::string json, derived;
    };
    std::map<std::uint32_t, ConfigTexts> m_configs;
    SpectrumPipeline m_spectra;
};

} // namespace radar::client
