#pragma once
// Writes a recording (docs/recording-format.md): frames with their configurations keyed by
// config_id, poses, device angles, gaps and annotations. Used by radar-record, the GUI's record
// button and the wizards. Thread-safe: every public call may come from any thread.
//
// Two kinds of failure, kept apart:
//  - bad input (a frame whose config_id was never added, seq going backwards, a config that is
//    not a JSON object): the call returns false, lastError() says why, nothing is written and
//    recording goes on;
//  - a write error (disk full, I/O error): recording stops, failed() turns true, error() says
//    what happened and how many frames the file keeps; everything committed before stays intact.

#include "recorderoptions.h"
#include "recordingtypes.h"
#include "sqlitedb.h"
#include "sqlitestatement.h"

#include "frame.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

namespace radar::recording {

class Recorder {
public:
    Recorder() = default;
    ~Recorder();
    Recorder(const Recorder &) = delete;
    Recorder &operator=(const Recorder &) = delete;

    // Creates a new file; an existing file is never overwritten. softwareVersion, startNs and
    // startUtc are filled in when empty / zero.
    bool create(const std::string &path, const SessionInfo &session, const RecorderOptions &options = {});
    // Continues an existing recording, migrating an older format version first.
    bool openAppend(const std::string &path, const RecorderOptions &options = {});

    bool addConfig(std::uint32_t configId, std::string_view json, std::string_view derivedJson,
                   std::uint64_t tNs = 0);
    bool hasConfig(std::uint32_t configId) const;
    bool writeFrame(const Frame &frame);
    bool addPose(const PoseRecord &pose);
    bool addDeviceAngle(const DeviceAngleRecord &angle);
    bool addAnnotation(const AnnotationRecord &annotation);
    // Frames known lost without a later frame to show it (e.g. acquisition ended in a gap).
    bool addGap(std::uint64_t firstSeq, std::uint64_t lastSeq, std::uint64_t tNs = 0);
    bool setSceneJson(std::string_view sceneJson);

    bool commit();  // commits pending data now
    bool close();   // commits, checkpoints the WAL into the file, closes; idempotent

    bool isOpen() const;
    bool failed() const;
    std::string error() const;      // the write error that stopped recording
    std::string lastError() const;  // why the last call returned false
    std::string path() const;

    std::uint64_t framesWritten() const;   // accepted, committed or pending
    std::uint64_t framesCommitted() const;
    std::uint64_t framesMissed() const;    // sum of gap lengths
    std::uint64_t gapCount() const;

private:
    using Clock = std::chrono::steady_clock;
    bool openConnection(const std::string &path, int flags);
    bool prepareStatements();
    bool loadState();
    void startCommitThread();
    void commitLoop();
    bool reject(std::string message);
    bool ensureTransaction();
    bool commitLocked();
    bool commitIfDueLocked();
    bool stepOrFail(SqliteStatement &stmt, const std::string &what);
    bool failLocked(const std::string &what);
    bool writeGapLocked(std::uint64_t first, std::uint64_t last, std::uint64_t tNs);
    bool trackChangesLocked(const Frame &frame);
    bool usableLocked();

    mutable std::mutex m_mutex;
    SqliteDb m_db;
    RecorderOptions m_options;
    std::string m_path;
    SqliteStatement m_insertFrame, m_insertConfig, m_insertGap, m_insertPose, m_insertAngle, m_insertNote;
    std::map<std::uint32_t, std::string> m_configs; // config_id -> json, to refuse conflicting re-adds
    bool m_inTransaction = false;
    bool m_failed = false;
    std::string m_error, m_lastError;
    std::uint64_t m_nextIdx = 0;
    std::uint64_t m_baseFrames = 0; // frames the file held when opened for appending
    std::optional<std::uint64_t> m_lastSeq;
    std::uint64_t m_written = 0, m_committed = 0, m_pendingFrames = 0, m_missed = 0, m_gaps = 0;
    std::optional<Pose> m_lastPose;
    std::optional<float> m_lastSweeper, m_lastPan, m_lastTilt;
    Clock::time_point m_lastCommit;

    std::thread m_thread;
    std::condition_variable m_wake;
    bool m_stop = false;
};

} // namespace radar::recording
