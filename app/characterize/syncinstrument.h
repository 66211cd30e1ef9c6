#pragma once
// The characterization procedures' Instrument (core/characterization/instrument.h) over the
// sync client's device API: each request is carried out inside begin() (the calls block until
// the device is there or the frames are in), and poll() hands the outcome back. Collected IF
// frames go into the run's recording first and come back as the core's spectra, the same way
// `analyse` reads them from the recording.

#include "handprompt.h"
#include "instrument.h"
#include "runrecorder.h"
#include "spectrumpipeline.h"
#include "syncdevices.h"

namespace radar::characterize {

class SyncInstrument : public characterization::Instrument {
public:
    SyncInstrument(client::SyncDevices &devices, RunRecorder &recorder, HandPrompt &hand, bool autoHandSteps);

    void begin(const characterization::Request &request) override;
    characterization::Reply::Status poll(characterization::Reply &reply) override;

    // The devices found by the first Probe (valid after it).
    const client::DevicePresence &presence() const { return m_presence; }

private:
    using Reply = characterization::Reply;
    void probe(Reply &reply);
    void collect(const characterization::Request &request, Reply &reply);
    void handStep(const characterization::Request &request, Reply &reply);
    // A device call's failure as the procedures tell them apart.
    void failure(const std::string &error, bool refusable, Reply &reply) const;

    client::SyncDevices &m_devices;
    RunRecorder &m_recorder;
    HandPrompt &m_hand;
    SpectrumPipeline m_spectra; // as `analyse` makes them from the recording
    client::DevicePresence m_presence;
    bool m_auto = false;
    Reply m_reply;
};

} // namespace radar::characterize
