#pragma once
// The acquisition loop of radar-record: continuous acquisition on the server, FETCh after the
// last seq received, every configuration recorded by its config_id, gaps counted from seq.
// Fetches are pipelined (several requests in flight, each asking for the frame after the one
// before it) so the round trip does not limit the frame rate, and received frames go through
// a FrameWriterQueue so a slow commit never delays the fetching.

#include "framewriterqueue.h"
#include "recorder.h"
#include "syncclient.h"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <vector>

namespace radar::record {

struct RecordLimits {
    std::uint64_t frames = 0;  // 0: no limit
    double seconds = 0;        // 0: no limit
    bool spectrum = false;     // FETC:SPEC? instead of FETC:IF?
    int pipelineDepth = 8;     // fetches in flight
};

class RecordSession {
public:
    RecordSession(client::SyncClient &client, recording::Recorder &recorder, const std::atomic<bool> &stop)
        : m_client(client), m_recorder(recorder), m_stop(stop)
    {
    }
    // Called about once a second and at the end with frames written, missed and elapsed seconds.
    void setProgress(std::function<void(std::uint64_t, std::uint64_t, double)> progress) { m_progress = std::move(progress); }

    // Runs until a limit is reached, `stop` turns true or something fails (then false, error()).
    bool run(const RecordLimits &limits);
    // Puts continuous acquisition back the way it was found.
    void restoreAcquisition();
    const std::string &error() const { return m_error; }

private:
    enum class Reply { Frame, Timeout, Failed };
    bool startAcquisition();
    bool recordConfig(std::uint32_t configId);
    bool sendFetch();
    Reply readFetch(Frame &frame);
    bool drain(std::vector<Frame> *keep);
    bool handle(Frame &&frame, const RecordLimits &limits);
    bool loop(const RecordLimits &limits);
    bool fail(const std::string &message);

    client::SyncClient &m_client;
    recording::Recorder &m_recorder;
    const std::atomic<bool> &m_stop;
    recording::FrameWriterQueue *m_queue = nullptr;
    std::set<std::uint32_t> m_configs; // config_ids handed to the queue
    std::function<void(std::uint64_t, std::uint64_t, double)> m_progress;
    std::string m_error;
    std::string m_header = "FETC:IF?";
    bool m_wasContinuous = true;
    bool m_haveSeq = false;
    std::uint64_t m_lastSeq = 0;
    std::uint64_t m_requestAfter = 0; // after_seq of the next request sent
    int m_inFlight = 0;
    int m_timeouts = 0;
    std::uint64_t m_received = 0;
};

} // namespace radar::record
