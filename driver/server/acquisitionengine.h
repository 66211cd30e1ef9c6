#pragma once
// The measurement pipeline after the thesis (4.3.5): an acquisition thread fills one of two raw
// buffers while the processing thread turns the other into IF and spectrum frames and target
// lists, which go into the ring of recent frames. A configuration change is picked up at the
// next acquisition boundary, so a frame never mixes two configurations.

#include "backend.h"
#include "framering.h"
#include "motiondevices.h"
#include "scpierror.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace radar::server {

class AcquisitionEngine {
public:
    AcquisitionEngine(std::unique_ptr<Backend> backend, bool fast, std::size_t ringFrames, std::size_t ringBytes = SIZE_MAX);
    ~AcquisitionEngine();

    bool start(std::string &error);
    void stop();

    // Called (from the processing thread) after each frame entered the ring.
    void setFrameListener(std::function<void()> listener);

    RadarConfig config() const;
    std::uint32_t configId() const;
    // The current configuration and its id, read as one consistent pair.
    std::uint32_t currentConfig(RadarConfig &out) const;
    // The configuration that had `id`, if it is one of the last kConfigHistory (frames of an
    // older configuration may still be in the ring or in flight when a client first sees them).
    bool configById(std::uint32_t id, RadarConfig &out) const;
    static constexpr std::size_t kConfigHistory = 64;
    // Validates with core's validate(); refused whole with -222/-221 and nothing changes.
    // An accepted change that differs from the current one bumps config_id.
    protocol::ScpiError setConfig(const RadarConfig &config);

    void setContinuous(bool on);
    bool continuous() const;
    // Starts one acquisition; returns the seq its frame will carry.
    std::uint64_t requestMeasurement();

    void setPose(const Pose &pose);
    Pose pose() const;
    // Seconds since the pose the frames carry was last given (POSE:AGE?): since the last POSE,
    // 0 while a simulated drive stamps its own pose on every frame, nothing before either.
    // A robot parked with its localisation running sends the same pose again and again: only
    // this tells it from a localisation that stopped.
    std::optional<double> poseAgeS() const;

    double nowS() const;
    // Simulated time (before start()): an acquisition's time advances by at least one frame
    // period per frame, so a drive unpaced by --fast runs its trajectory with the frames, not
    // the wall clock; between acquisitions it runs on with the wall clock.
    void setSimulatedTime(bool on) { m_simulatedTime = on; }
    // The clock of the devices and the simulated drive: nowS() in real time, simulated time ahead
    // of it otherwise. Motion and SIM:DRIV take their start times from it.
    double deviceNowS() const;
    // Pacing to readers (with simulated time only, where a frame's time does not follow the wall
    // clock): acquisition holds back while the slowest streaming reader is half a ring behind,
    // so a fast drive loses no frame to a client that reads slower than the simulator runs.
    // The network thread reports the slowest active reader's last seq; a report older than
    // kReaderActiveS counts as no reader (a stalled client holds acquisition back that long
    // at most).
    void setPaceToReaders(bool on) { m_paceToReaders = on; }
    bool pacesToReaders() const { return m_paceToReaders && m_simulatedTime; }
    void setReaderFloor(std::optional<std::uint64_t> lastSeqRead);
    // Long enough for a GUI thread that stalls a moment on a loaded machine (the workbench).
    static constexpr double kReaderActiveS = 3.0;
    // How far acquisition may run ahead of the slowest reader: half the frames the ring holds.
    std::uint64_t readerLagLimit() const;
    std::uint64_t framesHeldBackFor() const { return m_heldBack.load(); } // acquisitions that waited
    FrameRing &ring() { return m_ring; }
    MotionDevices &motion() { return m_motion; }
    Backend &backend() { return *m_backend; }
    std::string lastError() const;
    std::uint64_t acquisitions() const { return m_acquired.load(); }

private:
    struct Capture {
        std::uint64_t seq = 0;
        std::uint64_t tNs = 0;
        std::uint32_t configId = 0;
        RadarConfig config;
        AcquireContext context;
        std::vector<std::int16_t> codes;
    };
    class Processor;

    void acquisitionLoop();
    void processingLoop();
    bool waitForWork(bool &idle);
    bool applyPendingConfig(RadarConfig &config, DerivedParams &derived, std::uint32_t &id);
    AcquireContext makeContext(double tS) const;
    double acquisitionTime(std::chrono::steady_clock::time_point start, double periodS, bool afterIdle);
    void adoptRecorded(Capture &capture, RadarConfig &config, DerivedParams &derived, std::uint32_t &id);
    void setError(const std::string &error);
    void waitForReaders(std::uint64_t seq);

    std::unique_ptr<Backend> m_backend;
    bool m_fast;
    bool m_simulatedTime = false;
    std::atomic<double> m_simOffsetS{0}; // simulated time minus nowS() at the last frame
    std::atomic<double> m_simNextS{0};   // simulated time of the next frame
    std::atomic<bool> m_simStepping{false}; // continuous: the clock steps by frame periods
    double m_lastTS = -1;                // acquisition thread only
    FrameRing m_ring;
    MotionDevices m_motion;
    std::chrono::steady_clock::time_point m_epoch;

    mutable std::mutex m_mutex;
    std::condition_variable m_workCv;
    RadarConfig m_config;
    std::uint32_t m_configId = 1;
    std::deque<std::pair<std::uint32_t, RadarConfig>> m_configHistory; // newest last, guarded by m_mutex
    void rememberConfig(); // with m_mutex held
    bool m_continuous = false;
    std::uint64_t m_nextSeq = 1;
    std::uint64_t m_maxTicket = 0;
    Pose m_pose;
    std::optional<std::chrono::steady_clock::time_point> m_poseSetAt; // guarded by m_mutex
    std::string m_lastError;
    std::atomic<bool> m_running{false};
    bool m_acqDone = false; // guarded by m_bufferMutex

    // Two raw buffers handed between the threads (the thesis' degenerated round buffer).
    std::mutex m_bufferMutex;
    std::condition_variable m_bufferCv;
    std::deque<std::unique_ptr<Capture>> m_free;
    std::deque<std::unique_ptr<Capture>> m_filled;

    bool m_paceToReaders = false;
    std::mutex m_readerMutex;
    std::condition_variable m_readerCv;
    bool m_haveReader = false;          // guarded by m_readerMutex
    std::uint64_t m_readerFloor = 0;    // the slowest active reader's last seq
    double m_readerStampS = 0;          // nowS() of the report
    std::atomic<std::uint64_t> m_heldBack{0};

    std::function<void()> m_listener;
    std::atomic<std::uint64_t> m_acquired{0};
    std::thread m_acqThread;
    std::thread m_procThread;
};

} // namespace radar::server
