#include "presetstore.h"

#include "validation.h"

#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace radar;
using namespace radar::widgets;

TEST(PresetStore, BuiltInsAreValidAndTheThesisCombinationComesFirst)
{
    const auto presets = PresetStore::builtIns();
    ASSERT_GE(presets.size(), 2u);
    EXPECT_EQ(presets.front().config, RadarConfig{});
    for (const Preset &p : presets)
        EXPECT_TRUE(validate(p.config).empty()) << p.name.toStdString() << ": " << joinMessages(validate(p.config));
}

TEST(PresetStore, SavedPresetsLoadBackEqual)
{
    QTemporaryDir dir;
    PresetStore store(dir.path());
    RadarConfig c;
    c.processing.padding = 8;
    c.detector.mode = DetectorMode::Threshold;
    c.detector.thresholdDb = -42.5;
    QString error;
    ASSERT_TRUE(store.save("lab 1", c, error)) << error.toStdString();
    const auto all = store.all();
    ASSERT_EQ(all.size(), PresetStore::builtIns().size() + 1);
    EXPECT_EQ(all.back().name, "lab 1");
    EXPECT_FALSE(all.back().builtIn);
    EXPECT_EQ(all.back().config, c);
}

TEST(PresetStore, BadNamesAndBadFilesAreRefusedWithAReason)
{
    QTemporaryDir dir;
    PresetStore store(dir.path());
    QString error;
    EXPECT_FALSE(store.save("../escape", RadarConfig{}, error));
    EXPECT_TRUE(error.contains("not allowed"));
    RadarConfig invalid;
    invalid.adc.samples = 5;
    EXPECT_FALSE(store.save("bad", invalid, error));
    EXPECT_TRUE(error.contains("samples"));

    QFile junk(dir.filePath("junk.json"));
    ASSERT_TRUE(junk.open(QIODevice::WriteOnly));
    junk.write("{not json");
    junk.close();
    QFile unknown(dir.filePath("unknown.json"));
    ASSERT_TRUE(unknown.open(QIODevice::WriteOnly));
    unknown.write(R"({"padding": 4, "colour": "red"})");
    unknown.close();
    RadarConfig out;
    out.processing.padding = 3;
    EXPECT_FALSE(PresetStore::loadFile(dir.filePath("junk.json"), out, error));
    EXPECT_TRUE(error.contains("not valid JSON"));
    EXPECT_FALSE(PresetStore::loadFile(dir.filePath("unknown.json"), out, error));
    EXPECT_TRUE(error.contains("colour"));
    EXPECT_EQ(out.processing.padding, 3); // untouched
    store.all();
    EXPECT_EQ(store.problems().size(), 2);
}
