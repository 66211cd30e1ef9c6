// The exporters' JSON summaries of a recording whose stored texts are hostile: a scene nested
// 150,000 deep, which copying or dump() would overflow the stack on, is kept as a string.
#include "npyexporter.h"
#include "recorder.h"
#include "recordingreader.h"
#include "recordingtestutil.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <fstream>
#include <sstream>

using namespace radar;
using namespace radar::recording;
using namespace radar::exporting;
using namespace radar::recording::test;

TEST(ExportJson, ADeepStoredSceneIsExportedAsText)
{
    ScratchDir dir;
    const std::string path = dir.file("deep.radrec");
    const std::string deep = std::string(150000, '[') + std::string(150000, ']');
    {
        Recorder rec;
        ASSERT_TRUE(rec.create(path, SessionInfo{})) << rec.lastError();
        ASSERT_TRUE(rec.addConfig(1, configJson(RadarConfig{}, 1), derivedJson(RadarConfig{}))) << rec.lastError();
        ASSERT_TRUE(rec.setSceneJson(deep)) << rec.lastError();
        ASSERT_TRUE(rec.writeFrame(makeIfFrame(1, 1))) << rec.lastError();
        ASSERT_TRUE(rec.close()) << rec.lastError();
    }
    RecordingReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(path, error)) << error;
    NpyExporter npy;
    ASSERT_TRUE(npy.run(reader, dir.file("npy"), error)) << error;
    std::ifstream f(dir.file("npy") + "/session.json");
    std::stringstream text;
    text << f.rdbuf();
    const auto session = nlohmann::json::parse(text.str());
    EXPECT_EQ(session["scene"], deep);
}

TEST(ExportJson, ADeepStoredConfigDoesNotCrashTheNpyExporter)
{
    ScratchDir dir;
    const std::string path = dir.file("deepconfig.radrec");
    {
        Recorder rec;
        ASSERT_TRUE(rec.create(path, SessionInfo{})) << rec.lastError();
        ASSERT_TRUE(rec.addConfig(1, configJson(RadarConfig{}, 1), derivedJson(RadarConfig{}))) << rec.lastError();
        ASSERT_TRUE(rec.writeFrame(makeIfFrame(1, 1))) << rec.lastError();
        ASSERT_TRUE(rec.close()) << rec.lastError();
    }
    // The recorder refuses such text now; a damaged or crafted file may still hold it.
    std::string objects;
    for (int i = 0; i < 150000; ++i)
        objects += R"({"a":)";
    objects += "1" + std::string(150000, '}');
    sqlite3 *db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    sqlite3_stmt *stmt = nullptr;
    ASSERT_EQ(sqlite3_prepare_v2(db, "UPDATE configs SET derived_json = ?1", -1, &stmt, nullptr), SQLITE_OK);
    sqlite3_bind_text(stmt, 1, objects.c_str(), static_cast<int>(objects.size()), SQLITE_TRANSIENT);
    EXPECT_EQ(sqlite3_step(stmt), SQLITE_DONE);
    sqlite3_finalize(stmt);
    sqlite3_close(db);

    RecordingReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(path, error)) << error;
    NpyExporter npy;
    EXPECT_TRUE(npy.run(reader, dir.file("npy"), error)) << error;
}
