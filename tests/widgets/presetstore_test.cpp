#include "presetstore.h"

#include "validation.h"

#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace radar;
using namespace radar::widgets;

TEST(PresetStore, BuiltInsAreValidTheDefaultFirstThenTheThesisWholeCapture)
{
    const auto presets = PresetStore::builtIns();
    ASSERT_GE(presets.size(), 2u);
    EXPECT_EQ(presets.front().config, RadarConfig{});
    EXPECT_EQ(presets.front().config.processing.ramps, RampProcessing::PerRamp);
    // The thesis' processing: the same settings, processed as one whole capture.
    RadarConfig thesis;
    thesis.processing.ramps = RampProcessing::WholeCapture;
    EXPECT_EQ(presets[1].config, thesis);
    EXPECT_TRUE(presets[1].name.contains("whole capture")) << presets[1].name.toStdString();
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

TEST(PresetStore, HostileFilesAreRefusedWithoutHarm)
{
    QTemporaryDir dir;
    const auto write = [&](const char *name, const std::string &text) {
        QFile f(dir.filePath(name));
        EXPECT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(text.data(), static_cast<qint64>(text.size()));
        return dir.filePath(name);
    };
    // Copying or printing a value this deep overflowed the stack; 1e400 threw in other parsers.
    const std::string deep = R"({"samples": )" + std::string(150000, '[') + std::string(150000, ']') + "}";
    std::string objects;
    for (int i = 0; i < 150000; ++i)
        objects += R"({"a":)";
    objects += "1" + std::string(150000, '}');
    for (const auto &[name, text] : {std::pair{"deep.json", deep}, std::pair{"objects.json", objects},
                                     std::pair{"big.json", std::string(R"({"samples": 1e400})")}}) {
        RadarConfig out;
        out.processing.padding = 3;
        QString error;
        EXPECT_FALSE(PresetStore::loadFile(write(name, text), out, error)) << name;
        EXPECT_TRUE(error.contains("not valid JSON")) << error.toStdString();
        EXPECT_EQ(out.processing.padding, 3);
    }
    RadarConfig out;
    QString error;
    EXPECT_FALSE(PresetStore::loadFile(write("wrap.json", R"({"samples": 4294967584})"), out, error));
    EXPECT_TRUE(error.contains("4294967584")) << error.toStdString();
}
