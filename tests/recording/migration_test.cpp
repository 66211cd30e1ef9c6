// Old files keep opening: the committed version-1 fixture (fixtures/make-v1-fixture.py) reads
// as it is, and appending to it migrates it to the current version without losing anything.

#include "recordingtestutil.h"

#include "recorder.h"
#include "recordingreader.h"
#include "recordingschema.h"

#include <sqlite3.h>

using namespace radar;
using namespace radar::recording;
using namespace radar::recording::test;
namespace fs = std::filesystem;

namespace {

const std::string kFixture = std::string(RADAR_SOURCE_DIR) + "/tests/recording/fixtures/recording-v1.radrec";

std::string copyFixture(const ScratchDir &dir)
{
    const std::string path = dir.file("v1.radrec");
    fs::copy_file(kFixture, path);
    return path;
}

// The schema SQL SQLite stores, table by table, so two files can be compared.
std::string schemaOf(const std::string &path)
{
    sqlite3 *db = nullptr;
    sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
    sqlite3_stmt *st = nullptr;
    sqlite3_prepare_v2(db, "SELECT name, sql FROM sqlite_master ORDER BY name", -1, &st, nullptr);
    std::string out;
    while (sqlite3_step(st) == SQLITE_ROW)
        out += std::string(reinterpret_cast<const char *>(sqlite3_column_text(st, 0))) + ":" +
               reinterpret_cast<const char *>(sqlite3_column_text(st, 1)) + "\n";
    sqlite3_finalize(st);
    sqlite3_close(db);
    return out;
}

// Every table with its columns in order: what a migration must make equal to a new file.
std::string columnsOf(const std::string &path)
{
    sqlite3 *db = nullptr;
    sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
    sqlite3_stmt *st = nullptr;
    sqlite3_prepare_v2(db,
                       "SELECT m.name, group_concat(p.name, ',') FROM sqlite_master m, pragma_table_info(m.name) p "
                       "WHERE m.type = 'table' GROUP BY m.name ORDER BY m.name",
                       -1, &st, nullptr);
    std::string out;
    while (sqlite3_step(st) == SQLITE_ROW)
        out += std::string(reinterpret_cast<const char *>(sqlite3_column_text(st, 0))) + ":" +
               reinterpret_cast<const char *>(sqlite3_column_text(st, 1)) + "\n";
    sqlite3_finalize(st);
    sqlite3_close(db);
    return out;
}

void expectFixtureFrames(RecordingReader &reader)
{
    ASSERT_EQ(reader.frameCount(), 3u);
    const std::uint64_t seqs[] = {100, 101, 103};
    std::string error;
    for (std::uint64_t i = 0; i < 3; ++i) {
        Frame f;
        ASSERT_TRUE(reader.readFrame(i, f, error)) << error;
        expectSameFrame(f, makeIfFrame(seqs[i], 1, 16));
    }
}

} // namespace

TEST(RecordingMigration, FixtureIsTheVersionOneSchema)
{
    ScratchDir dir;
    const std::string fresh = dir.file("fresh-v1.db");
    SqliteDb db;
    std::string error;
    ASSERT_TRUE(db.open(fresh, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, error));
    ASSERT_TRUE(db.exec(RecordingSchema::ddl(1), error)) << error;
    db.close();
    EXPECT_EQ(schemaOf(kFixture), schemaOf(fresh));
}

TEST(RecordingMigration, VersionOneFileOpensReadOnlyWithEverythingItHas)
{
    ScratchDir dir;
    const std::string path = copyFixture(dir);
    RecordingReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(path, error)) << error;
    EXPECT_EQ(reader.formatVersion(), 1);
    EXPECT_EQ(reader.session().idn, "IGEP,Lambda-SIM,0,0.0.9");
    EXPECT_EQ(reader.session().sceneJson, "");
    ASSERT_EQ(reader.configs().size(), 1u);
    EXPECT_EQ(reader.configs()[0].firstNs, 0u);
    RadarConfig config;
    EXPECT_TRUE(fromJson(nlohmann::json::parse(reader.configs()[0].json), RadarConfig{}, config).empty());
    EXPECT_EQ(config.adc.samples, 16);
    expectFixtureFrames(reader);
    std::vector<GapRecord> gaps;
    ASSERT_TRUE(reader.gaps(gaps, error));
    ASSERT_EQ(gaps.size(), 1u);
    EXPECT_EQ(gaps[0].firstSeq, 102u);
    std::vector<AnnotationRecord> notes;
    EXPECT_TRUE(reader.annotations(notes, error));
    EXPECT_TRUE(notes.empty());
    std::vector<DeviceAngleRecord> angles;
    EXPECT_TRUE(reader.deviceAngles(angles, error));
    EXPECT_TRUE(angles.empty());
    reader.close();
    // Reading never upgrades the file.
    SqliteDb db;
    ASSERT_TRUE(db.open(path, SQLITE_OPEN_READONLY, error));
    EXPECT_EQ(db.queryInt("PRAGMA user_version", error), 1);
}

TEST(RecordingMigration, AppendingMigratesToTheCurrentVersionAndKeepsOldData)
{
    ScratchDir dir;
    const std::string path = copyFixture(dir);
    Recorder rec;
    ASSERT_TRUE(rec.openAppend(path)) << rec.lastError();
    ASSERT_TRUE(rec.writeFrame(makeIfFrame(104, 1, 16))) << rec.lastError();
    ASSERT_TRUE(rec.addAnnotation({1, "note", "appended after migration", 104}));
    ASSERT_TRUE(rec.close());
    RecordingReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(path, error)) << error;
    EXPECT_EQ(reader.formatVersion(), kFormatVersion);
    ASSERT_EQ(reader.frameCount(), 4u);
    Frame f;
    ASSERT_TRUE(reader.readFrame(0, f, error));
    expectSameFrame(f, makeIfFrame(100, 1, 16));
    ASSERT_TRUE(reader.readFrame(3, f, error));
    expectSameFrame(f, makeIfFrame(104, 1, 16));
    std::vector<AnnotationRecord> notes;
    ASSERT_TRUE(reader.annotations(notes, error));
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_EQ(notes[0].text, "appended after migration");
    // The migrated schema is the same as a new file's.
    const std::string fresh = dir.file("fresh.radrec");
    Recorder fresher;
    ASSERT_TRUE(fresher.create(fresh, SessionInfo{}));
    fresher.close();
    EXPECT_EQ(columnsOf(path), columnsOf(fresh));
    EXPECT_NE(columnsOf(path).find("annotations:id,t_ns,kind,text,seq"), std::string::npos) << columnsOf(path);
}
