#include "recorder.h"

#include "recordingschema.h"
#include "wallclock.h"

#include "framecodec.h"
#include "jsonparse.h"
#include "radar/version.h"

#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include <filesystem>

namespace radar::recording {
namespace {

constexpr const char *kInsertFrame =
    "INSERT INTO frames(idx, seq, t_ns, kind, config_id, x, y, z, heading_deg, sweeper_deg, pan_deg, tilt_deg, "
    "count, payload) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14)";

std::string describeWriteError(int code, const std::string &sqliteMessage)
{
    switch (code & 0xff) {
    case SQLITE_FULL:
        return "the disk is full or the file reached its size limit (" + sqliteMessage + ")";
    case SQLITE_IOERR:
        return "the disk reported a write error (" + sqliteMessage + ")";
    case SQLITE_READONLY:
        return "the file became read-only (" + sqliteMessage + ")";
    default:
        return sqliteMessage;
    }
}

bool sameFloat(float a, float b) { return a == b || (a != a && b != b); }

bool samePose(const Pose &a, const Pose &b)
{
    return sameFloat(a.x, b.x) && sameFloat(a.y, b.y) && sameFloat(a.z, b.z) && sameFloat(a.headingDeg, b.headingDeg);
}

} // namespace

Recorder::~Recorder() { close(); }

bool Recorder::openConnection(const std::string &path, int flags)
{
    std::string error;
    if (!m_db.open(path, flags, error))
        return reject("cannot open " + path + " for recording: " + error);
    // WAL: readers (a GUI following a recording) never block the writer, and a killed writer
    // leaves a WAL that the next open replays up to its last commit.
    if (!m_db.exec("PRAGMA journal_mode=WAL", error) ||
        !m_db.exec(m_options.fullSync ? "PRAGMA synchronous=FULL" : "PRAGMA synchronous=NORMAL", error)) {
        m_db.close();
        return reject("cannot set up " + path + " for recording: " + error);
    }
    if (m_options.maxPageCount > 0)
        m_db.exec("PRAGMA max_page_count=" + std::to_string(m_options.maxPageCount), error);
    m_path = path;
    return true;
}

bool Recorder::create(const std::string &path, const SessionInfo &sessionIn, const RecorderOptions &options)
{
    std::lock_guard lock(m_mutex);
    if (m_db.isOpen())
        return reject("the recorder already has " + m_path + " open; close it first");
    std::error_code ec;
    if (std::filesystem::exists(path, ec))
        return reject(path + " already exists; a recording is never overwritten, choose another name");
    if (options.commitInterval.count() <= 0 || options.commitInterval.count() > 1000)
        return reject("commit interval " + std::to_string(options.commitInterval.count()) +
                      " ms is outside the allowed 1-1000 ms");
    m_options = options;
    if (!openConnection(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE))
        return false;
    SessionInfo session = sessionIn;
    if (session.softwareVersion.empty())
        session.softwareVersion = radar::kVersion;
    if (session.startNs == 0)
        session.startNs = wallClockNs();
    if (session.startUtc.empty())
        session.startUtc = utcString(session.startNs);
    std::string error;
    bool ok = RecordingSchema::create(m_db, error);
    if (ok) {
        SqliteStatement insert(m_db.handle(),
                               "INSERT INTO session(id, format_version, software_version, idn, source, start_ns, "
                               "start_utc, scene_json) VALUES (1, ?1, ?2, ?3, ?4, ?5, ?6, ?7)");
        insert.bindInt(1, kFormatVersion);
        insert.bindText(2, session.softwareVersion);
        insert.bindText(3, session.idn);
        insert.bindText(4, session.source);
        insert.bindInt(5, static_cast<std::int64_t>(session.startNs));
        insert.bindText(6, session.startUtc);
        insert.bindText(7, session.sceneJson);
        ok = insert.ok() && insert.step() == SQLITE_DONE;
        if (!ok)
            error = m_db.lastError();
    }
    if (!ok || !prepareStatements()) {
        m_db.close();
        std::filesystem::remove(path, ec);
        return reject("cannot create the recording " + path + ": " + (ok ? m_lastError : error));
    }
    startCommitThread();
    return true;
}

bool Recorder::openAppend(const std::string &path, const RecorderOptions &options)
{
    std::lock_guard lock(m_mutex);
    if (m_db.isOpen())
        return reject("the recorder already has " + m_path + " open; close it first");
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        return reject(path + " does not exist; use create() for a new recording");
    m_options = options;
    if (!openConnection(path, SQLITE_OPEN_READWRITE))
        return false;
    std::string error;
    const auto appId = m_db.queryInt("PRAGMA application_id", error);
    const auto version = m_db.queryInt("PRAGMA user_version", error);
    bool ok = appId && version && *appId == kApplicationId;
    if (!ok)
        error = "it is not a radar recording";
    else if (*version > kFormatVersion) {
        ok = false;
        error = "it has format version " + std::to_string(*version) + ", newer than this software's " +
                std::to_string(kFormatVersion);
    } else if (*version < kFormatVersion)
        ok = RecordingSchema::migrate(m_db, static_cast<int>(*version), error);
    if (ok && !(prepareStatements() && loadState())) {
        ok = false;
        error = m_lastError;
    }
    if (!ok) {
        m_db.close();
        return reject("cannot append to " + path + ": " + error);
    }
    startCommitThread();
    return true;
}

bool Recorder::prepareStatements()
{
    sqlite3 *h = m_db.handle();
    m_insertFrame = SqliteStatement(h, kInsertFrame);
    m_insertConfig = SqliteStatement(h, "INSERT INTO configs(config_id, json, derived_json, first_ns) VALUES (?1, ?2, ?3, ?4)");
    m_insertGap = SqliteStatement(h, "INSERT INTO gaps(first_seq, last_seq, t_ns) VALUES (?1, ?2, ?3)");
    m_insertPose = SqliteStatement(h, "INSERT INTO poses(t_ns, x, y, z, heading_deg, source) VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
    m_insertAngle = SqliteStatement(h, "INSERT INTO device_angles(t_ns, device, value) VALUES (?1, ?2, ?3)");
    m_insertNote = SqliteStatement(h, "INSERT INTO annotations(t_ns, kind, text, seq) VALUES (?1, ?2, ?3, ?4)");
    for (const SqliteStatement *s : {&m_insertFrame, &m_insertConfig, &m_insertGap, &m_insertPose, &m_insertAngle, &m_insertNote})
        if (!s->ok())
            return reject("cannot prepare the recording statements: " + s->prepareError());
    return true;
}

bool Recorder::loadState()
{
    std::string error;
    SqliteStatement configs(m_db.handle(), "SELECT config_id, json FROM configs");
    while (configs.ok() && configs.step() == SQLITE_ROW)
        m_configs[static_cast<std::uint32_t>(configs.columnInt(0))] = configs.columnText(1);
    SqliteStatement last(m_db.handle(), "SELECT idx, seq FROM frames ORDER BY idx DESC LIMIT 1");
    if (last.ok() && last.step() == SQLITE_ROW) {
        m_nextIdx = static_cast<std::uint64_t>(last.columnInt(0)) + 1;
        m_baseFrames = m_nextIdx;
        m_lastSeq = static_cast<std::uint64_t>(last.columnInt(1));
    }
    if (!last.ok())
        return reject("cannot read the recording: " + last.prepareError());
    return true;
}

void Recorder::startCommitThread()
{
    m_lastCommit = Clock::now();
    m_stop = false;
    if (m_options.backgroundCommit)
        m_thread = std::thread([this] { commitLoop(); });
}

void Recorder::commitLoop()
{
    std::unique_lock lock(m_mutex);
    while (!m_stop) {
        m_wake.wait_for(lock, m_options.commitInterval / 4);
        if (!m_stop && m_inTransaction && !m_failed)
            commitIfDueLocked();
    }
}

bool Recorder::reject(std::string message)
{
    m_lastError = std::move(message);
    return false;
}

bool Recorder::usableLocked()
{
    if (!m_db.isOpen())
        return reject("no recording is open");
    if (m_failed)
        return reject("recording has stopped: " + m_error);
    return true;
}

bool Recorder::ensureTransaction()
{
    if (m_inTransaction)
        return true;
    std::string error;
    if (!m_db.exec("BEGIN IMMEDIATE", error))
        return failLocked("starting a transaction");
    m_inTransaction = true;
    return true;
}

bool Recorder::commitLocked()
{
    if (!m_inTransaction)
        return true;
    std::string error;
    if (!m_db.exec("COMMIT", error))
        return failLocked("committing");
    m_inTransaction = false;
    m_committed += m_pendingFrames;
    m_pendingFrames = 0;
    m_lastCommit = Clock::now();
    return true;
}

bool Recorder::commitIfDueLocked()
{
    if (m_pendingFrames >= m_options.commitFrames || Clock::now() - m_lastCommit >= m_options.commitInterval)
        return commitLocked();
    return true;
}

bool Recorder::failLocked(const std::string &what)
{
    const int code = m_db.lastErrorCode();
    const std::string cause = describeWriteError(code, m_db.lastError());
    std::string ignored;
    if (m_inTransaction)
        m_db.exec("ROLLBACK", ignored);
    m_inTransaction = false;
    // Ask the file what it keeps rather than trusting the count: a failed COMMIT may still have
    // committed (SQLite reports a failed checkpoint after a good commit).
    std::uint64_t kept = m_baseFrames + m_committed;
    if (const auto count = m_db.queryInt("SELECT count(*) FROM frames", ignored)) {
        kept = static_cast<std::uint64_t>(*count);
        m_committed = kept >= m_baseFrames ? kept - m_baseFrames : 0;
    }
    m_pendingFrames = 0;
    m_failed = true;
    m_error = "recording stopped while " + what + ": " + cause + "; " + m_path + " keeps the " +
              std::to_string(kept) + " frames committed before";
    m_lastError = m_error;
    return false;
}

bool Recorder::stepOrFail(SqliteStatement &stmt, const std::string &what)
{
    const int rc = stmt.step();
    stmt.reset();
    if (rc == SQLITE_DONE)
        return true;
    return failLocked(what);
}

bool Recorder::addConfig(std::uint32_t configId, std::string_view json, std::string_view derivedJson, std::uint64_t tNs)
{
    std::lock_guard lock(m_mutex);
    if (!usableLocked())
        return false;
    for (const auto &[name, text] : {std::pair{"configuration", json}, std::pair{"derived parameters", derivedJson}}) {
        // Core's parser: text no reader could load later (1e400, nesting beyond 64) is refused now.
        nlohmann::json parsed;
        std::string why;
        if (!parseJson(text, parsed, why) || !parsed.is_object())
            return reject(std::string("the ") + name + " of config_id " + std::to_string(configId) +
                          " is not a JSON object (expected the CONFigure:" +
                          (std::string_view(name) == "configuration" ? "ALL?" : "DERived?") + " answer)" +
                          (why.empty() ? "" : ": " + why));
    }
    if (const auto it = m_configs.find(configId); it != m_configs.end()) {
        if (it->second == json)
            return true;
        return reject("config_id " + std::to_string(configId) + " is already recorded with a different configuration");
    }
    if (!ensureTransaction())
        return false;
    m_insertConfig.bindInt(1, configId);
    m_insertConfig.bindText(2, json);
    m_insertConfig.bindText(3, derivedJson);
    m_insertConfig.bindInt(4, static_cast<std::int64_t>(tNs ? tNs : wallClockNs()));
    if (!stepOrFail(m_insertConfig, "writing config_id " + std::to_string(configId)))
        return false;
    m_configs[configId] = std::string(json);
    return commitIfDueLocked();
}

bool Recorder::hasConfig(std::uint32_t configId) const
{
    std::lock_guard lock(m_mutex);
    return m_configs.count(configId) != 0;
}

bool Recorder::writeFrame(const Frame &frame)
{
    std::lock_guard lock(m_mutex);
    if (!usableLocked())
        return false;
    if (!m_configs.count(frame.configId))
        return reject("frame seq " + std::to_string(frame.seq) + " has config_id " + std::to_string(frame.configId) +
                      ", which was not added with addConfig() first");
    if (m_lastSeq && frame.seq <= *m_lastSeq)
        return reject("frame seq " + std::to_string(frame.seq) + " is not after the last recorded seq " +
                      std::to_string(*m_lastSeq) + "; seq must increase");
    if (frame.kind != FrameKind::If && frame.kind != FrameKind::Spectrum)
        return reject("frame seq " + std::to_string(frame.seq) + " has unknown kind " +
                      std::to_string(static_cast<std::uint32_t>(frame.kind)) + " (allowed: 0 IF, 1 SPECTRUM)");
    if (!ensureTransaction())
        return false;
    if (m_options.detectGaps && m_lastSeq && frame.seq > *m_lastSeq + 1 &&
        !writeGapLocked(*m_lastSeq + 1, frame.seq - 1, wallClockNs()))
        return false;
    if (m_options.trackFrameChanges && !trackChangesLocked(frame))
        return false;
    const std::vector<std::uint8_t> payload = encodePayload(frame);
    SqliteStatement &s = m_insertFrame;
    s.bindInt(1, static_cast<std::int64_t>(m_nextIdx));
    s.bindInt(2, static_cast<std::int64_t>(frame.seq));
    s.bindInt(3, static_cast<std::int64_t>(frame.tNs));
    s.bindInt(4, static_cast<std::int64_t>(frame.kind));
    s.bindInt(5, frame.configId);
    s.bindDouble(6, frame.pose.x);
    s.bindDouble(7, frame.pose.y);
    s.bindDouble(8, frame.pose.z);
    s.bindDouble(9, frame.pose.headingDeg);
    s.bindDouble(10, frame.sweeperDeg);
    s.bindDouble(11, frame.panDeg);
    s.bindDouble(12, frame.tiltDeg);
    s.bindInt(13, frame.count());
    s.bindBlob(14, payload);
    if (!stepOrFail(s, "writing frame seq " + std::to_string(frame.seq)))
        return false;
    ++m_nextIdx;
    ++m_written;
    ++m_pendingFrames;
    m_lastSeq = frame.seq;
    return commitIfDueLocked();
}

bool Recorder::writeGapLocked(std::uint64_t first, std::uint64_t last, std::uint64_t tNs)
{
    m_insertGap.bindInt(1, static_cast<std::int64_t>(first));
    m_insertGap.bindInt(2, static_cast<std::int64_t>(last));
    m_insertGap.bindInt(3, static_cast<std::int64_t>(tNs));
    if (!stepOrFail(m_insertGap, "writing the gap " + std::to_string(first) + "-" + std::to_string(last)))
        return false;
    m_missed += last - first + 1;
    ++m_gaps;
    return true;
}

bool Recorder::trackChangesLocked(const Frame &frame)
{
    if (frame.pose.known() && (!m_lastPose || !samePose(*m_lastPose, frame.pose))) {
        m_insertPose.bindInt(1, static_cast<std::int64_t>(frame.tNs));
        m_insertPose.bindDouble(2, frame.pose.x);
        m_insertPose.bindDouble(3, frame.pose.y);
        m_insertPose.bindDouble(4, frame.pose.z);
        m_insertPose.bindDouble(5, frame.pose.headingDeg);
        m_insertPose.bindText(6, "frame");
        if (!stepOrFail(m_insertPose, "writing a pose"))
            return false;
        m_lastPose = frame.pose;
    }
    const std::pair<const char *, std::pair<float, std::optional<float> *>> angles[] = {
        {"sweeper", {frame.sweeperDeg, &m_lastSweeper}},
        {"pan", {frame.panDeg, &m_lastPan}},
        {"tilt", {frame.tiltDeg, &m_lastTilt}}};
    for (const auto &[device, value] : angles) {
        auto &last = *value.second;
        if (last && sameFloat(*last, value.first))
            continue;
        m_insertAngle.bindInt(1, static_cast<std::int64_t>(frame.tNs));
        m_insertAngle.bindText(2, device);
        m_insertAngle.bindDouble(3, value.first);
        if (!stepOrFail(m_insertAngle, std::string("writing the ") + device + " angle"))
            return false;
        last = value.first;
    }
    return true;
}

bool Recorder::addPose(const PoseRecord &pose)
{
    std::lock_guard lock(m_mutex);
    if (!usableLocked() || !ensureTransaction())
        return false;
    m_insertPose.bindInt(1, static_cast<std::int64_t>(pose.tNs ? pose.tNs : wallClockNs()));
    m_insertPose.bindDouble(2, pose.x);
    m_insertPose.bindDouble(3, pose.y);
    m_insertPose.bindDouble(4, pose.z);
    m_insertPose.bindDouble(5, pose.headingDeg);
    m_insertPose.bindText(6, pose.source);
    return stepOrFail(m_insertPose, "writing a pose") && commitIfDueLocked();
}

bool Recorder::addDeviceAngle(const DeviceAngleRecord &angle)
{
    std::lock_guard lock(m_mutex);
    if (!usableLocked())
        return false;
    if (angle.device != "sweeper" && angle.device != "pan" && angle.device != "tilt" && angle.device != "stage")
        return reject("unknown device \"" + angle.device + "\" (allowed: sweeper, pan, tilt, stage)");
    if (angle.value != angle.value)
        return reject("the " + angle.device + " value is not a number");
    if (!ensureTransaction())
        return false;
    m_insertAngle.bindInt(1, static_cast<std::int64_t>(angle.tNs ? angle.tNs : wallClockNs()));
    m_insertAngle.bindText(2, angle.device);
    m_insertAngle.bindDouble(3, angle.value);
    return stepOrFail(m_insertAngle, "writing a device angle") && commitIfDueLocked();
}

bool Recorder::addAnnotation(const AnnotationRecord &note)
{
    std::lock_guard lock(m_mutex);
    if (!usableLocked())
        return false;
    if (note.kind.empty())
        return reject("an annotation needs a kind (e.g. \"note\" or \"wizard_step\")");
    if (!ensureTransaction())
        return false;
    m_insertNote.bindInt(1, static_cast<std::int64_t>(note.tNs ? note.tNs : wallClockNs()));
    m_insertNote.bindText(2, note.kind);
    m_insertNote.bindText(3, note.text);
    if (note.seq >= 0)
        m_insertNote.bindInt(4, note.seq);
    else
        m_insertNote.bindNull(4);
    return stepOrFail(m_insertNote, "writing an annotation") && commitIfDueLocked();
}

bool Recorder::addGap(std::uint64_t firstSeq, std::uint64_t lastSeq, std::uint64_t tNs)
{
    std::lock_guard lock(m_mutex);
    if (!usableLocked())
        return false;
    if (lastSeq < firstSeq)
        return reject("gap " + std::to_string(firstSeq) + "-" + std::to_string(lastSeq) + " ends before it starts");
    if (m_lastSeq && firstSeq <= *m_lastSeq)
        return reject("gap starting at seq " + std::to_string(firstSeq) + " is not after the last recorded seq " +
                      std::to_string(*m_lastSeq));
    if (!ensureTransaction() || !writeGapLocked(firstSeq, lastSeq, tNs ? tNs : wallClockNs()))
        return false;
    m_lastSeq = lastSeq;
    return commitIfDueLocked();
}

bool Recorder::setSceneJson(std::string_view sceneJson)
{
    std::lock_guard lock(m_mutex);
    if (!usableLocked() || !ensureTransaction())
        return false;
    SqliteStatement update(m_db.handle(), "UPDATE session SET scene_json = ?1");
    update.bindText(1, sceneJson);
    return stepOrFail(update, "writing the scene") && commitIfDueLocked();
}

bool Recorder::commit()
{
    std::lock_guard lock(m_mutex);
    return usableLocked() && commitLocked();
}

bool Recorder::close()
{
    {
        std::lock_guard lock(m_mutex);
        m_stop = true;
    }
    m_wake.notify_all();
    if (m_thread.joinable())
        m_thread.join();
    std::lock_guard lock(m_mutex);
    if (!m_db.isOpen())
        return !m_failed;
    bool ok = !m_failed && commitLocked();
    if (ok) {
        // Fold the WAL into the file so a finished recording is one self-contained file.
        std::string ignored;
        m_db.exec("PRAGMA wal_checkpoint(TRUNCATE)", ignored);
    }
    m_insertFrame = {};
    m_insertConfig = {};
    m_insertGap = {};
    m_insertPose = {};
    m_insertAngle = {};
    m_insertNote = {};
    m_db.close();
    return ok;
}

bool Recorder::isOpen() const
{
    std::lock_guard lock(m_mutex);
    return m_db.isOpen();
}

bool Recorder::failed() const
{
    std::lock_guard lock(m_mutex);
    return m_failed;
}

std::string Recorder::error() const
{
    std::lock_guard lock(m_mutex);
    return m_error;
}

std::string Recorder::lastError() const
{
    std::lock_guard lock(m_mutex);
    return m_lastError;
}

std::string Recorder::path() const
{
    std::lock_guard lock(m_mutex);
    return m_path;
}

std::uint64_t Recorder::framesWritten() const
{
    std::lock_guard lock(m_mutex);
    return m_written;
}

std::uint64_t Recorder::framesCommitted() const
{
    std::lock_guard lock(m_mutex);
    return m_committed;
}

std::uint64_t Recorder::framesMissed() const
{
    std::lock_guard lock(m_mutex);
    return m_missed;
}

std::uint64_t Recorder::gapCount() const
{
    std::lock_guard lock(m_mutex);
    return m_gaps;
}

} // namespace radar::recording
