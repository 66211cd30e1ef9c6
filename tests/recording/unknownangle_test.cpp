// Unknown values on frames: a NaN device angle (sweeper, pan, tilt) or pose keeps the frame and
// is stored as SQL NULL, which every reader (ours, plain SQLite, older format versions) sees as
// unknown. Before format version 3, device_angles.value was NOT NULL and one NaN angle stopped
// the whole recording.

#include "recordingtestutil.h"

#include "recorder.h"
#include "recordingreader.h"
#include "recordingschema.h"

#include <sqlite3.h>

#include <limits>

using namespace radar;
using namespace radar::recording;
using namespace radar::recording::test;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// Frames 0..5; frame 2 has no sweeper angle, frame 3 neither pan nor tilt, frame 4 no pose.
std::vector<Frame> framesWithUnknowns(std::uint64_t firstSeq = 0)
{
    std::vector<Frame> frames;
    for (std::uint64_t i = 0; i < 6; ++i)
        frames.push_back(makeIfFrame(firstSeq + i, 1, 16));
    frames[2].sweeperDeg = kNaN;
    frames[3].panDeg = kNaN;
    frames[3].tiltDeg = kNaN;
    frames[4].pose = {};
    return frames;
}

// Rows of one column, NULL as "NULL", as any SQLite client sees them.
std::vector<std::string> columnText(const std::string &path, const std::string &sql)
{
    sqlite3 *db = nullptr;
    std::vector<std::string> out;
    if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
        sqlite3_close(db);
        return {"cannot open"};
    }
    sqlite3_stmt *st = nullptr;
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &st, nullptr) != SQLITE_OK)
        out.push_back(std::string("bad sql: ") + sqlite3_errmsg(db));
    while (st && sqlite3_step(st) == SQLITE_ROW)
        out.push_back(sqlite3_column_type(st, 0) == SQLITE_NULL
                          ? "NULL"
                          : reinterpret_cast<const char *>(sqlite3_column_text(st, 0)));
    sqlite3_finalize(st);
    sqlite3_close(db);
    return out;
}

void expectFramesRead(RecordingReader &reader, const std::vector<Frame> &frames, std::uint64_t fromIndex = 0)
{
    std::string error;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        Frame f;
        ASSERT_TRUE(reader.readFrame(fromIndex + i, f, error)) << error;
        expectSameFrame(f, frames[i]);
    }
}

} // namespace

TEST(RecordingUnknownValues, NaNAnglesKeepTheFrameAndReadBackAsUnknown)
{
    ScratchDir dir;
    const std::string path = dir.file("nan.radrec");
    Recorder rec;
    ASSERT_TRUE(rec.create(path, SessionInfo{}));
    ASSERT_TRUE(rec.addConfig(1, configJson(RadarConfig{}, 1), derivedJson(RadarConfig{})));
    const std::vector<Frame> frames = framesWithUnknowns();
    for (const Frame &f : frames)
        ASSERT_TRUE(rec.writeFrame(f)) << "seq " << f.seq << ": " << rec.lastError();
    EXPECT_FALSE(rec.failed()) << rec.error();
    ASSERT_TRUE(rec.close()) << rec.error();

    RecordingReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(path, error)) << error;
    ASSERT_EQ(reader.frameCount(), frames.size());
    expectFramesRead(reader, frames);

    // The change log says when each angle became unknown and when it came back.
    std::vector<DeviceAngleRecord> angles;
    ASSERT_TRUE(reader.deviceAngles(angles, error)) << error;
    std::vector<std::pair<std::uint64_t, std::string>> unknown;
    for (const DeviceAngleRecord &a : angles)
        if (std::isnan(a.value))
            unknown.emplace_back(a.tNs, a.device);
    EXPECT_EQ(unknown, (std::vector<std::pair<std::uint64_t, std::string>>{
                           {frames[2].tNs, "sweeper"}, {frames[3].tNs, "pan"}, {frames[3].tNs, "tilt"}}));
    const auto back = std::find_if(angles.begin(), angles.end(), [&](const DeviceAngleRecord &a) {
        return a.device == "pan" && a.tNs == frames[4].tNs;
    });
    ASSERT_NE(back, angles.end());
    EXPECT_EQ(back->value, frames[4].panDeg);

    // External readers see SQL NULL (Python's None, NaN in a NumPy float array).
    EXPECT_EQ(columnText(path, "SELECT sweeper_deg FROM frames WHERE idx = 2"), (std::vector<std::string>{"NULL"}));
    EXPECT_EQ(columnText(path, "SELECT x FROM frames WHERE idx = 4"), (std::vector<std::string>{"NULL"}));
    EXPECT_EQ(columnText(path, "SELECT count(*) FROM device_angles WHERE value IS NULL"),
              (std::vector<std::string>{"3"}));
}

// An unknown pose is never logged as a pose change, and the pose columns hold NULL.
TEST(RecordingUnknownValues, UnknownPoseIsNullAndNotAPoseChange)
{
    ScratchDir dir;
    const std::string path = dir.file("pose.radrec");
    Recorder rec;
    ASSERT_TRUE(rec.create(path, SessionInfo{}));
    ASSERT_TRUE(rec.addConfig(1, configJson(RadarConfig{}, 1), derivedJson(RadarConfig{})));
    Frame partly = makeIfFrame(0, 1, 16);
    partly.pose.z = kNaN; // z unknown: x, y and heading still make a pose
    ASSERT_TRUE(rec.writeFrame(partly)) << rec.lastError();
    Frame none = makeIfFrame(1, 1, 16);
    none.pose = {};
    ASSERT_TRUE(rec.writeFrame(none)) << rec.lastError();
    ASSERT_TRUE(rec.close()) << rec.error();
    RecordingReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(path, error)) << error;
    expectFramesRead(reader, {partly, none});
    std::vector<PoseRecord> poses;
    ASSERT_TRUE(reader.poses(poses, error)) << error;
    ASSERT_EQ(poses.size(), 1u);
    EXPECT_TRUE(std::isnan(poses[0].z));
    EXPECT_EQ(poses[0].x, partly.pose.x);
}

// A version-2 file (device_angles.value NOT NULL) takes a NaN angle after appending migrated it;
// its old rows survive the migration.
TEST(RecordingUnknownValues, VersionTwoFileMigratesAndTakesUnknownAngles)
{
    ScratchDir dir;
    const std::string path = dir.file("v2.radrec");
    {
        SqliteDb db;
        std::string error;
        ASSERT_TRUE(db.open(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, error)) << error;
        ASSERT_TRUE(db.exec(RecordingSchema::ddl(2) + "PRAGMA user_version = 2; PRAGMA application_id = " +
                                std::to_string(kApplicationId) + ";" +
                                "INSERT INTO session VALUES (1, 2, '0.1', 'x', 'y', 1, 'z', '');"
                                "INSERT INTO configs VALUES (1, '" + configJson(RadarConfig{}, 1) + "', '" +
                                derivedJson(RadarConfig{}) + "', 5);"
                                "INSERT INTO device_angles(t_ns, device, value) VALUES (7, 'stage', 0.25);",
                            error))
            << error;
    }
    RecordingReader before;
    std::string error;
    ASSERT_TRUE(before.open(path, error)) << error;
    EXPECT_EQ(before.formatVersion(), 2);
    before.close();

    Recorder rec;
    ASSERT_TRUE(rec.openAppend(path)) << rec.lastError();
    const std::vector<Frame> frames = framesWithUnknowns(10);
    for (const Frame &f : frames)
        ASSERT_TRUE(rec.writeFrame(f)) << "seq " << f.seq << ": " << rec.lastError();
    ASSERT_TRUE(rec.close()) << rec.error();

    RecordingReader reader;
    ASSERT_TRUE(reader.open(path, error)) << error;
    EXPECT_EQ(reader.formatVersion(), kFormatVersion);
    expectFramesRead(reader, frames);
    std::vector<DeviceAngleRecord> angles;
    ASSERT_TRUE(reader.deviceAngles(angles, error)) << error;
    ASSERT_FALSE(angles.empty());
    EXPECT_EQ(angles[0].device, "stage");
    EXPECT_EQ(angles[0].value, 0.25);
    EXPECT_EQ(std::count_if(angles.begin(), angles.end(), [](const auto &a) { return std::isnan(a.value); }), 3);
    EXPECT_EQ(columnText(path, "SELECT count(*) FROM pragma_table_info('device_angles') WHERE name = 'value' AND "
                               "\"notnull\" = 0"),
              (std::vector<std::string>{"1"}));
}

// A NULL angle in a frame row (a file written by another tool, or by a recorder that did not
// log changes) reads as unknown, not as 0 degrees.
TEST(RecordingUnknownValues, NullAngleWrittenByAnotherToolReadsAsUnknown)
{
    ScratchDir dir;
    const std::string path = dir.file("other.radrec");
    Recorder rec;
    RecorderOptions options;
    options.trackFrameChanges = false;
    ASSERT_TRUE(rec.create(path, SessionInfo{}, options));
    ASSERT_TRUE(rec.addConfig(1, configJson(RadarConfig{}, 1), derivedJson(RadarConfig{})));
    ASSERT_TRUE(rec.writeFrame(makeIfFrame(0, 1, 16)));
    ASSERT_TRUE(rec.close());
    {
        SqliteDb db;
        std::string error;
        ASSERT_TRUE(db.open(path, SQLITE_OPEN_READWRITE, error)) << error;
        ASSERT_TRUE(db.exec("UPDATE frames SET tilt_deg = NULL", error)) << error;
    }
    RecordingReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(path, error)) << error;
    Frame f;
    ASSERT_TRUE(reader.readFrame(0, f, error)) << error;
    EXPECT_TRUE(std::isnan(f.tiltDeg)) << f.tiltDeg;
    EXPECT_EQ(f.panDeg, 1.5f);
}
