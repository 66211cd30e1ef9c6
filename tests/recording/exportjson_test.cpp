// The exporters' JSON summaries of a recording whose stored texts are hostile: a scene nested
// 150,000 deep, which copying or dump() would overflow the stack on, is kept as a string.
#include "npyexporter.h"
#include "recorder.h"
#include "recordingreader.h"
#include "recordingtestutil.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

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
