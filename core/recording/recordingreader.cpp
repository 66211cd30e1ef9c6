#include "recordingreader.h"

#include "framerow.h"
#include "recordingschema.h"

#include <sqlite3.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace radar::recording {
namespace {

namespace fs = std::filesystem;

std::uint32_t bigEndian(const unsigned char *p, int bytes)
{
    std::uint32_t v = 0;
    for (int i = 0; i < bytes; ++i)
        v = (v << 8) | p[i];
    return v;
}

std::uint64_t fileSize(const fs::path &path)
{
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    return ec ? 0 : static_cast<std::uint64_t>(size);
}

// Frames are idx 0, 1, 2...: a row another tool gave a negative idx is outside the recording
// (no read reaches it) instead of turning max(idx) + 1 into 2^64 - 92 frames.
std::uint64_t frameCountFrom(const SqliteStatement &maxIdxRow)
{
    if (maxIdxRow.columnIsNull(0) || maxIdxRow.columnInt(0) < 0)
        return 0;
    return static_cast<std::uint64_t>(maxIdxRow.columnInt(0)) + 1;
}

} // namespace

bool RecordingReader::fail(std::string &error, const std::string &message)
{
    error = message;
    close();
    return false;
}

std::string RecordingReader::corrupt(const std::string &what) const
{
    return m_path + " is a damaged recording (" + what + ")";
}

// Looks at the SQLite header before SQLite does, so that "not a recording" and "truncated" get
// their own messages instead of SQLite's generic ones.
bool RecordingReader::checkFile(const std::string &path, std::string &error) const
{
    std::error_code ec;
    if (!fs::exists(path, ec)) {
        error = path + " does not exist";
        return false;
    }
    if (!fs::is_regular_file(path, ec)) {
        error = path + " is not a file, so not a recording";
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    std::array<unsigned char, 100> header{};
    in.read(reinterpret_cast<char *>(header.data()), header.size());
    const auto got = static_cast<std::size_t>(in.gcount());
    if (!in.good() && got == 0) {
        error = fileSize(path) == 0 ? path + " is empty, not a recording" : path + " cannot be read";
        return false;
    }
    static constexpr char kMagic[] = "SQLite format 3";
    if (got < 100 || !std::equal(kMagic, kMagic + 16, header.begin())) {
        error = path + " is not a recording (not an SQLite database)";
        return false;
    }
    std::uint64_t pageSize = bigEndian(&header[16], 2);
    if (pageSize == 1)
        pageSize = 65536;
    const std::uint32_t changeCounter = bigEndian(&header[24], 4);
    const std::uint32_t pages = bigEndian(&header[28], 4);
    const std::uint32_t validFor = bigEndian(&header[92], 4);
    // A non-empty WAL may legitimately hold pages the main file does not have yet.
    const bool walHoldsData = fileSize(path + "-wal") > 0;
    const std::uint64_t size = fileSize(path);
    if (!walHoldsData && pageSize >= 512 && changeCounter == validFor && pages > 0 && size < pages * pageSize) {
        error = path + " is truncated: it holds " + std::to_string(size) + " bytes but its header says " +
                std::to_string(pages * pageSize) + "; the recording cannot be read";
        return false;
    }
    return true;
}

bool RecordingReader::open(const std::string &path, std::string &error)
{
    close();
    error.clear();
    if (!checkFile(path, error))
        return false;
    m_path = path;
    std::string sqliteError;
    if (!m_db.open(path, SQLITE_OPEN_READONLY, sqliteError))
        return fail(error, "cannot open " + path + ": " + sqliteError);
    if (!openOnReadOnlyMedium(error))
        return false;
    return checkIdentity(error) && loadSession(error) && loadConfigs(error) && loadCounts(error);
}

// A WAL file needs its -shm beside it even to be read; on a read-only folder or medium SQLite
// cannot create it. A finished recording has no WAL content, so it is opened as immutable
// there; an unfinished one (WAL with commits) cannot be replayed in place, and we say so.
bool RecordingReader::openOnReadOnlyMedium(std::string &error)
{
    std::string probe;
    if (m_db.queryInt("PRAGMA user_version", probe))
        return true;
    const int code = m_db.lastErrorCode() & 0xff;
    if (code != SQLITE_READONLY && code != SQLITE_CANTOPEN)
        return true; // not a read-only location: checkIdentity() reports it
    if (fileSize(m_path + "-wal") > 0)
        return fail(error, m_path + " is in a read-only location and its WAL (" + m_path +
                               "-wal) holds commits that can only be replayed where the file is writable; copy "
                               "the recording with its -wal and -shm files to a writable folder");
    std::string uri = "file:";
    for (const char c : m_path) {
        if (c == '?' || c == '#' || c == '%') {
            char hex[4];
            std::snprintf(hex, sizeof hex, "%%%02X", static_cast<unsigned char>(c));
            uri += hex;
        } else {
            uri += c;
        }
    }
    uri += "?immutable=1";
    std::string sqliteError;
    if (!m_db.open(uri, SQLITE_OPEN_READONLY, sqliteError))
        return fail(error, "cannot open " + m_path + ": " + sqliteError);
    return true;
}

bool RecordingReader::checkIdentity(std::string &error)
{
    std::string e;
    const auto appId = m_db.queryInt("PRAGMA application_id", e);
    const auto version = m_db.queryInt("PRAGMA user_version", e);
    if (!appId || !version)
        return fail(error, corrupt(e));
    if (!m_db.tableExists("frames", e) && e.empty() && *appId != kApplicationId)
        return fail(error, m_path + " is not a recording (an SQLite database without a frames table)");
    if (!e.empty())
        return fail(error, corrupt(e));
    if (*appId != kApplicationId)
        return fail(error, m_path + " is not a recording of this format (SQLite application_id " +
                               std::to_string(*appId) + ", expected " + std::to_string(kApplicationId) + ")");
    if (*version > kFormatVersion)
        return fail(error, m_path + " has recording format version " + std::to_string(*version) +
                               ", newer than this software reads (" + std::to_string(kOldestFormatVersion) + " to " +
                               std::to_string(kFormatVersion) + "); please update the workbench");
    if (*version < kOldestFormatVersion)
        return fail(error, m_path + " has no recording format version (user_version " + std::to_string(*version) +
                               "); it is not a finished recording");
    m_session.formatVersion = static_cast<int>(*version);
    m_hasV2Tables = *version >= 2;
    for (const char *table : {"session", "configs", "frames", "gaps", "poses"})
        if (!m_db.tableExists(table, e))
            return fail(error, e.empty() ? corrupt(std::string("table ") + table + " is missing") : corrupt(e));
    return true;
}

bool RecordingReader::loadSession(std::string &error)
{
    const std::string sql = std::string("SELECT format_version, software_version, idn, source, start_ns, start_utc") +
                            (m_hasV2Tables ? ", scene_json" : "") + " FROM session WHERE id = 1";
    SqliteStatement s(m_db.handle(), sql);
    if (!s.ok())
        return fail(error, corrupt(s.prepareError()));
    const int rc = s.step();
    if (rc != SQLITE_ROW)
        return fail(error, corrupt(rc == SQLITE_DONE ? "the session row is missing" : m_db.lastError()));
    m_session.softwareVersion = s.columnText(1);
    m_session.idn = s.columnText(2);
    m_session.source = s.columnText(3);
    m_session.startNs = static_cast<std::uint64_t>(s.columnInt(4));
    m_session.startUtc = s.columnText(5);
    if (m_hasV2Tables)
        m_session.sceneJson = s.columnText(6);
    return true;
}

bool RecordingReader::loadConfigs(std::string &error)
{
    m_configs.clear();
    SqliteStatement s(m_db.handle(), std::string("SELECT config_id, json, derived_json") +
                                         (m_hasV2Tables ? ", first_ns" : "") + " FROM configs ORDER BY config_id");
    if (!s.ok())
        return fail(error, corrupt(s.prepareError()));
    int rc;
    while ((rc = s.step()) == SQLITE_ROW) {
        ConfigRecord c;
        c.configId = static_cast<std::uint32_t>(s.columnInt(0));
        c.json = s.columnText(1);
        c.derivedJson = s.columnText(2);
        c.firstNs = m_hasV2Tables ? static_cast<std::uint64_t>(s.columnInt(3)) : 0;
        m_configs.push_back(std::move(c));
    }
    if (rc != SQLITE_DONE)
        return fail(error, corrupt(m_db.lastError()));
    return true;
}

bool RecordingReader::loadCounts(std::string &error)
{
    SqliteStatement s(m_db.handle(), "SELECT max(idx), min(t_ns), max(t_ns) FROM frames");
    if (!s.ok() || s.step() != SQLITE_ROW)
        return fail(error, corrupt(s.ok() ? m_db.lastError() : s.prepareError()));
    m_frameCount = frameCountFrom(s);
    m_firstNs = static_cast<std::uint64_t>(s.columnInt(1));
    m_lastNs = static_cast<std::uint64_t>(s.columnInt(2));
    const std::string select = std::string("SELECT ") + kFrameColumns + " FROM frames ";
    m_byIndex = SqliteStatement(m_db.handle(), select + "WHERE idx = ?1");
    m_bySeq = SqliteStatement(m_db.handle(), select + "WHERE seq = ?1 ORDER BY idx LIMIT 1");
    m_seqIndex = SqliteStatement(m_db.handle(), "SELECT idx FROM frames WHERE seq >= ?1 ORDER BY seq, idx LIMIT 1");
    m_timeIndex = SqliteStatement(m_db.handle(), "SELECT idx FROM frames WHERE t_ns >= ?1 ORDER BY t_ns, idx LIMIT 1");
    for (const SqliteStatement *st : {&m_byIndex, &m_bySeq, &m_seqIndex, &m_timeIndex})
        if (!st->ok())
            return fail(error, corrupt(st->prepareError()));
    return true;
}

void RecordingReader::close()
{
    m_byIndex = {};
    m_bySeq = {};
    m_seqIndex = {};
    m_timeIndex = {};
    m_db.close();
    m_session = {};
    m_configs.clear();
    m_frameCount = 0;
    m_firstNs = m_lastNs = 0;
}

bool RecordingReader::refresh(std::string &error)
{
    if (!isOpen()) {
        error = "no recording is open";
        return false;
    }
    SqliteStatement s(m_db.handle(), "SELECT max(idx), max(t_ns) FROM frames");
    if (!s.ok() || s.step() != SQLITE_ROW) {
        error = corrupt(s.ok() ? m_db.lastError() : s.prepareError());
        return false;
    }
    m_frameCount = frameCountFrom(s);
    m_lastNs = static_cast<std::uint64_t>(s.columnInt(1));
    if (m_firstNs == 0 && m_frameCount > 0) {
        std::string ignored;
        m_firstNs = static_cast<std::uint64_t>(m_db.queryInt("SELECT min(t_ns) FROM frames", ignored).value_or(0));
    }
    std::vector<ConfigRecord> keep = m_configs;
    if (!loadConfigs(error)) {
        m_configs = std::move(keep);
        return false;
    }
    return true;
}

const ConfigRecord *RecordingReader::config(std::uint32_t configId) const
{
    for (const ConfigRecord &c : m_configs)
        if (c.configId == configId)
            return &c;
    return nullptr;
}

bool RecordingReader::readFrame(std::uint64_t index, Frame &frame, std::string &error)
{
    if (!isOpen()) {
        error = "no recording is open";
        return false;
    }
    if (index >= m_frameCount) {
        error = "frame index " + std::to_string(index) + " is outside the recording (0 to " +
                std::to_string(m_frameCount) + " exclusive)";
        return false;
    }
    m_byIndex.reset();
    m_byIndex.bindInt(1, static_cast<std::int64_t>(index));
    const int rc = m_byIndex.step();
    bool ok = false;
    if (rc == SQLITE_ROW)
        ok = frameFromRow(m_byIndex, frame, error);
    else if (rc == SQLITE_DONE)
        error = corrupt("frame " + std::to_string(index) + " is missing");
    else
        error = corrupt(m_db.lastError());
    m_byIndex.reset();
    return ok;
}

bool RecordingReader::readFrameBySeq(std::uint64_t seq, Frame &frame, std::string &error)
{
    if (!isOpen()) {
        error = "no recording is open";
        return false;
    }
    m_bySeq.reset();
    m_bySeq.bindInt(1, static_cast<std::int64_t>(seq));
    const int rc = m_bySeq.step();
    bool ok = false;
    if (rc == SQLITE_ROW)
        ok = frameFromRow(m_bySeq, frame, error);
    else if (rc == SQLITE_DONE)
        error = "the recording has no frame with seq " + std::to_string(seq);
    else
        error = corrupt(m_db.lastError());
    m_bySeq.reset();
    return ok;
}

bool RecordingReader::readFrameAtTime(std::uint64_t tNs, Frame &frame, std::string &error)
{
    const auto index = indexAtTime(tNs);
    if (!index) {
        error = "the recording has no frame at or after t_ns " + std::to_string(tNs) + " (it ends at " +
                std::to_string(m_lastNs) + ")";
        return false;
    }
    return readFrame(*index, frame, error);
}

std::optional<std::uint64_t> RecordingReader::firstIndexWhere(SqliteStatement &stmt, std::uint64_t value)
{
    if (!isOpen())
        return std::nullopt;
    stmt.reset();
    stmt.bindInt(1, static_cast<std::int64_t>(value));
    std::optional<std::uint64_t> result;
    if (stmt.step() == SQLITE_ROW)
        result = static_cast<std::uint64_t>(stmt.columnInt(0));
    stmt.reset();
    return result;
}

std::optional<std::uint64_t> RecordingReader::indexOfSeq(std::uint64_t seq) { return firstIndexWhere(m_seqIndex, seq); }

std::optional<std::uint64_t> RecordingReader::indexAtTime(std::uint64_t tNs) { return firstIndexWhere(m_timeIndex, tNs); }

bool RecordingReader::shapes(std::vector<Shape> &out, std::string &error)
{
    out.clear();
    SqliteStatement s(m_db.handle(), "SELECT kind, count, config_id, count(*) FROM frames GROUP BY kind, count, "
                                     "config_id ORDER BY kind, count, config_id");
    int rc = s.ok() ? SQLITE_OK : SQLITE_ERROR;
    while (s.ok() && (rc = s.step()) == SQLITE_ROW) {
        const std::int64_t kind = s.columnInt(0);
        if (kind != 0 && kind != 1) {
            error = corrupt("frames of unknown kind " + std::to_string(kind));
            return false;
        }
        const auto fk = static_cast<FrameKind>(kind);
        const auto count = static_cast<std::uint32_t>(s.columnInt(1));
        if (out.empty() || out.back().kind != fk || out.back().count != count)
            out.push_back({fk, count, 0, {}});
        out.back().frames += static_cast<std::uint64_t>(s.columnInt(3));
        out.back().configIds.push_back(static_cast<std::uint32_t>(s.columnInt(2)));
    }
    if (rc != SQLITE_DONE)
        error = corrupt(s.ok() ? m_db.lastError() : s.prepareError());
    return rc == SQLITE_DONE;
}

bool RecordingReader::gaps(std::vector<GapRecord> &out, std::string &error)
{
    out.clear();
    SqliteStatement s(m_db.handle(), "SELECT first_seq, last_seq, t_ns FROM gaps ORDER BY first_seq");
    int rc = s.ok() ? SQLITE_OK : SQLITE_ERROR;
    while (s.ok() && (rc = s.step()) == SQLITE_ROW)
        out.push_back({static_cast<std::uint64_t>(s.columnInt(0)), static_cast<std::uint64_t>(s.columnInt(1)),
                       static_cast<std::uint64_t>(s.columnInt(2))});
    if (rc != SQLITE_DONE)
        error = corrupt(s.ok() ? m_db.lastError() : s.prepareError());
    return rc == SQLITE_DONE;
}

bool RecordingReader::poses(std::vector<PoseRecord> &out, std::string &error)
{
    out.clear();
    SqliteStatement s(m_db.handle(), "SELECT t_ns, x, y, z, heading_deg, source FROM poses ORDER BY id");
    int rc = s.ok() ? SQLITE_OK : SQLITE_ERROR;
    while (s.ok() && (rc = s.step()) == SQLITE_ROW)
        out.push_back({static_cast<std::uint64_t>(s.columnInt(0)), s.columnDouble(1), s.columnDouble(2),
                       s.columnDouble(3), s.columnDouble(4), s.columnText(5)});
    if (rc != SQLITE_DONE)
        error = corrupt(s.ok() ? m_db.lastError() : s.prepareError());
    return rc == SQLITE_DONE;
}

bool RecordingReader::deviceAngles(std::vector<DeviceAngleRecord> &out, std::string &error)
{
    out.clear();
    if (!m_hasV2Tables)
        return true; // version 1 had no device_angles table
    SqliteStatement s(m_db.handle(), "SELECT t_ns, device, value FROM device_angles ORDER BY id");
    int rc = s.ok() ? SQLITE_OK : SQLITE_ERROR;
    while (s.ok() && (rc = s.step()) == SQLITE_ROW)
        out.push_back({static_cast<std::uint64_t>(s.columnInt(0)), s.columnText(1), s.columnDouble(2)});
    if (rc != SQLITE_DONE)
        error = corrupt(s.ok() ? m_db.lastError() : s.prepareError());
    return rc == SQLITE_DONE;
}

bool RecordingReader::annotations(std::vector<AnnotationRecord> &out, std::string &error)
{
    out.clear();
    if (!m_hasV2Tables)
        return true; // version 1 had no annotations table
    SqliteStatement s(m_db.handle(), "SELECT t_ns, kind, text, seq FROM annotations ORDER BY id");
    int rc = s.ok() ? SQLITE_OK : SQLITE_ERROR;
    while (s.ok() && (rc = s.step()) == SQLITE_ROW)
        out.push_back({static_cast<std::uint64_t>(s.columnInt(0)), s.columnText(1), s.columnText(2),
                       s.columnIsNull(3) ? -1 : s.columnInt(3)});
    if (rc != SQLITE_DONE)
        error = corrupt(s.ok() ? m_db.lastError() : s.prepareError());
    return rc == SQLITE_DONE;
}

std::string RecordingReader::verify()
{
    if (!isOpen())
        return "no recording is open";
    SqliteStatement s(m_db.handle(), "PRAGMA quick_check");
    if (!s.ok())
        return corrupt(s.prepareError());
    const int rc = s.step();
    if (rc != SQLITE_ROW)
        return corrupt(m_db.lastError());
    const std::string result = s.columnText(0);
    return result == "ok" ? std::string() : corrupt(result);
}

} // namespace radar::recording
