#pragma once
// Opens a recording read-only (docs/recording-format.md) and reads everything in it. Opening
// tells apart, each with one clear sentence: a missing file, a file that is not a recording, a
// corrupt or truncated file, and a file of a newer format version than this software reads.
// Older versions open as they are (nothing is written to the file); tables an old version did
// not have read as empty.
//
// The file may still be growing (a recorder writing it, WAL lets both work at once): refresh()
// picks up frames committed since open().

#include "framecursor.h"
#include "recordingtypes.h"
#include "sqlitedb.h"
#include "sqlitestatement.h"

#include "frame.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace radar::recording {

class RecordingReader {
public:
    RecordingReader() = default;
    RecordingReader(const RecordingReader &) = delete;
    RecordingReader &operator=(const RecordingReader &) = delete;

    bool open(const std::string &path, std::string &error);
    void close();
    bool isOpen() const { return m_db.isOpen(); }
    const std::string &path() const { return m_path; }

    int formatVersion() const { return m_session.formatVersion; }
    const SessionInfo &session() const { return m_session; }
    const std::vector<ConfigRecord> &configs() const { return m_configs; }
    const ConfigRecord *config(std::uint32_t configId) const;

    std::uint64_t frameCount() const { return m_frameCount; }
    bool refresh(std::string &error);

    bool readFrame(std::uint64_t index, Frame &frame, std::string &error);
    bool readFrameBySeq(std::uint64_t seq, Frame &frame, std::string &error);
    // The first frame (in recording order) taken at or after tNs.
    bool readFrameAtTime(std::uint64_t tNs, Frame &frame, std::string &error);
    // Index of the first frame (in recording order) with seq >= `seq` / t_ns >= `tNs`; nullopt
    // when every frame is before it.
    std::optional<std::uint64_t> indexOfSeq(std::uint64_t seq);
    std::optional<std::uint64_t> indexAtTime(std::uint64_t tNs);
    // First and last frame time, 0 when empty.
    std::uint64_t firstTimeNs() const { return m_firstNs; }
    std::uint64_t lastTimeNs() const { return m_lastNs; }

    // The distinct payload shapes with their frame counts, in (kind, count) order: what an
    // exporter needs to size one array per shape before streaming the frames.
    struct Shape {
        FrameKind kind = FrameKind::If;
        std::uint32_t count = 0;
        std::uint64_t frames = 0;
        std::vector<std::uint32_t> configIds;
    };
    bool shapes(std::vector<Shape> &out, std::string &error);

    FrameCursor cursor(std::uint64_t fromIndex = 0) const { return FrameCursor(m_db.handle(), fromIndex); }

    bool gaps(std::vector<GapRecord> &out, std::string &error);
    bool poses(std::vector<PoseRecord> &out, std::string &error);
    bool deviceAngles(std::vector<DeviceAngleRecord> &out, std::string &error);
    bool annotations(std::vector<AnnotationRecord> &out, std::string &error);

    // Full integrity check of every page (PRAGMA quick_check): slower than open(), which only
    // checks what it reads. Empty string when the file is sound.
    std::string verify();

private:
    bool checkFile(const std::string &path, std::string &error) const;
    bool openOnReadOnlyMedium(std::string &error);
    bool checkIdentity(std::string &error);
    bool loadSession(std::string &error);
    bool loadConfigs(std::string &error);
    bool loadCounts(std::string &error);
    bool fail(std::string &error, const std::string &message);
    std::optional<std::uint64_t> firstIndexWhere(SqliteStatement &stmt, std::uint64_t value);
    std::string corrupt(const std::string &what) const;

    SqliteDb m_db;
    std::string m_path;
    SessionInfo m_session;
    std::vector<ConfigRecord> m_configs;
    std::uint64_t m_frameCount = 0;
    std::uint64_t m_firstNs = 0, m_lastNs = 0;
    bool m_hasV2Tables = false;
    SqliteStatement m_byIndex, m_bySeq, m_seqIndex, m_timeIndex;
};

} // namespace radar::recording
