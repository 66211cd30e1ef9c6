// Values another tool (or a damaged file) can put in a valid SQLite recording: the wrong type in
// a column, indexes at the ends of the 64-bit range, times beyond 2^63, the few NULLs the schema
// allows where the recorder never writes them. Each file must open or be refused with a reason, each frame read or be
// reported damaged by index, and a looping replay keep delivering frames at a bounded pace
// (manual clock) or end with a reason. The byte-level counterpart is driver/fuzz/recordingfuzzer.

#include "recordingtestutil.h"

#include "manualclock.h"
#include "recorder.h"
#include "recordingreader.h"
#include "replaysource.h"
#include "sqlitedb.h"

#include <sqlite3.h>

using namespace radar;
using namespace radar::recording;
using namespace radar::recording::test;

namespace {

const char *const kOddValues[] = {
    "UPDATE frames SET idx = 9223372036854775807 WHERE idx = 3",
    "UPDATE frames SET idx = -5 WHERE idx = 0",
    "UPDATE frames SET idx = idx - 100",
    "UPDATE frames SET t_ns = -1 WHERE idx = 2",
    "UPDATE frames SET t_ns = 1e300 WHERE idx = 2",
    "UPDATE frames SET t_ns = 'soon' WHERE idx = 2",
    "UPDATE frames SET seq = -9223372036854775808 WHERE idx = 1",
    "UPDATE frames SET seq = 5 WHERE idx = 4",
    "UPDATE frames SET kind = 'IF' WHERE idx = 1",
    "UPDATE frames SET kind = 7 WHERE idx = 1",
    "UPDATE frames SET count = -1 WHERE idx = 1",
    "UPDATE frames SET count = 4294967297 WHERE idx = 1",
    "UPDATE frames SET payload = zeroblob(0) WHERE idx = 1",
    "UPDATE frames SET payload = 'text, not a blob' WHERE idx = 1",
    "UPDATE frames SET payload = zeroblob(3) WHERE idx = 1",
    "UPDATE frames SET config_id = 99 WHERE idx = 1",
    "UPDATE frames SET config_id = -1 WHERE idx = 1",
    "UPDATE frames SET x = 'north', sweeper_deg = X'00' WHERE idx = 1",
    "UPDATE frames SET pan_deg = 1e308 * 10 WHERE idx = 1",
    "UPDATE frames SET x = NULL, y = NULL, sweeper_deg = NULL, tilt_deg = NULL",
    "DELETE FROM frames WHERE idx BETWEEN 2 AND 5",
    "DELETE FROM frames WHERE idx > 0",
    "UPDATE configs SET json = '[1, 2, 3]'",
    "UPDATE configs SET json = '', derived_json = X'FF'",
    "UPDATE configs SET config_id = 4294967296",
    "UPDATE session SET start_ns = 'yesterday', format_version = -3",
    "DELETE FROM session",
    "UPDATE gaps SET first_seq = 10, last_seq = 2",
    "UPDATE gaps SET first_seq = 'x'",
    "UPDATE device_angles SET value = 'up', t_ns = 'x'",
    "UPDATE annotations SET seq = 'x', text = X'FF00'",
    "UPDATE poses SET t_ns = 1e19, source = 5",
    "DROP TABLE annotations",
    "DROP INDEX frames_t_ns; DROP INDEX frames_seq",
    "PRAGMA user_version = 0",
    "PRAGMA user_version = 1",
};

std::string writeSample(const ScratchDir &dir)
{
    const std::string path = dir.file("sample.radrec");
    Recorder rec;
    EXPECT_TRUE(rec.create(path, SessionInfo{}));
    EXPECT_TRUE(rec.addConfig(1, configJson(RadarConfig{}, 1), derivedJson(RadarConfig{})));
    for (std::uint64_t seq = 0; seq < 8; ++seq)
        EXPECT_TRUE(rec.writeFrame(seq < 6 ? makeIfFrame(seq, 1, 16) : makeSpectrumFrame(seq, 1, 9)));
    EXPECT_TRUE(rec.addGap(20, 21, 5));
    EXPECT_TRUE(rec.addPose({7, 1, 2, 3, 4, "localisation"}));
    EXPECT_TRUE(rec.addAnnotation({3, "note", "odd", 2}));
    EXPECT_TRUE(rec.close());
    return path;
}

void exercise(const std::string &path)
{
    RecordingReader reader;
    std::string error;
    if (!reader.open(path, error)) {
        EXPECT_FALSE(error.empty());
        return;
    }
    std::vector<RecordingReader::Shape> shapes;
    std::vector<GapRecord> gaps;
    std::vector<PoseRecord> poses;
    std::vector<DeviceAngleRecord> angles;
    std::vector<AnnotationRecord> notes;
    for (bool ok : {reader.shapes(shapes, error), reader.gaps(gaps, error), reader.poses(poses, error),
                    reader.deviceAngles(angles, error), reader.annotations(notes, error)})
        if (!ok) {
            EXPECT_FALSE(error.empty());
        }
    FrameCursor cursor = reader.cursor();
    Frame frame;
    int frames = 0;
    while (frames < 100 && cursor.next(frame, error))
        ++frames;
    const std::uint64_t n = reader.frameCount();
    for (std::uint64_t index : {std::uint64_t{0}, n / 2, n - 1, n})
        if (!reader.readFrame(index, frame, error)) {
            EXPECT_FALSE(error.empty()) << index;
        }
    reader.close();

    ManualClock clock;
    ReplaySource replay(&clock);
    if (!replay.open(path, error)) {
        EXPECT_FALSE(error.empty());
        return;
    }
    replay.setLoop(true);
    replay.setMonotonic(true);
    for (int i = 0; i < 30; ++i) {
        if (replay.waitFrame(frame, 2 * ReplaySource::kMaxStepNs))
            continue;
        ASSERT_TRUE(replay.atEnd()) << "the replay stalled at frame " << replay.position();
        EXPECT_FALSE(replay.error().empty());
        break;
    }
}

} // namespace

TEST(RecordingOddValues, EveryOddValueOpensOrIsRefusedAndNeverStallsTheReplay)
{
    ScratchDir dir;
    const std::string sample = writeSample(dir);
    for (const char *sql : kOddValues) {
        SCOPED_TRACE(sql);
        const std::string path = dir.file("odd.radrec");
        std::filesystem::remove(path);
        std::filesystem::copy_file(sample, path);
        {
            SqliteDb db;
            std::string error;
            ASSERT_TRUE(db.open(path, SQLITE_OPEN_READWRITE, error)) << error;
            ASSERT_TRUE(db.exec(sql, error)) << error;
            db.exec("PRAGMA wal_checkpoint(TRUNCATE)", error);
        }
        exercise(path);
    }
}
