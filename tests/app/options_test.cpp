#include "options.h"

#include <QTemporaryFile>

#include <gtest/gtest.h>

using namespace radar::workbench;

namespace {
ParseResult parse(QStringList args, Options &o, QString &m)
{
    args.prepend("radar-workbench");
    return parseOptions(args, o, m);
}
} // namespace

TEST(Options, NoArgumentIsTheBuiltInSimulator)
{
    Options o;
    QString m;
    ASSERT_EQ(parse({}, o, m), ParseResult::Run);
    EXPECT_EQ(o.source, Options::Source::BuiltInSim);
    EXPECT_TRUE(o.scenePath.isEmpty());
    EXPECT_LT(o.quitAfterS, 0);
}

TEST(Options, ConnectTakesHostAndPort)
{
    Options o;
    QString m;
    ASSERT_EQ(parse({"--connect", "10.0.0.7:6000", "--lang", "CS"}, o, m), ParseResult::Run);
    EXPECT_EQ(o.source, Options::Source::Connect);
    EXPECT_EQ(o.host, "10.0.0.7");
    EXPECT_EQ(o.port, 6000);
    EXPECT_EQ(o.language, "cs");
}

TEST(Options, BadUsageNamesWhatIsWrong)
{
    Options o;
    QString m;
    EXPECT_EQ(parse({"--connect", "radar"}, o, m), ParseResult::Error);
    EXPECT_TRUE(m.contains("HOST:PORT"));
    EXPECT_EQ(parse({"--lang", "de"}, o, m), ParseResult::Error);
    EXPECT_TRUE(m.contains("en or cs"));
    EXPECT_EQ(parse({"--screenshot", "a.png"}, o, m), ParseResult::Error);
    EXPECT_TRUE(m.contains("--quit-after"));
    EXPECT_EQ(parse({"--quit-after", "soon"}, o, m), ParseResult::Error);
    EXPECT_EQ(parse({"--sim", "/nonexistent/scene.json"}, o, m), ParseResult::Error);
    EXPECT_TRUE(m.contains("/nonexistent/scene.json"));
    QTemporaryFile f;
    ASSERT_TRUE(f.open());
    EXPECT_EQ(parse({"--sim", f.fileName(), "--replay", f.fileName()}, o, m), ParseResult::Error);
    EXPECT_TRUE(m.contains("exclude"));
    EXPECT_EQ(parse({"stray"}, o, m), ParseResult::Error);
    EXPECT_EQ(parse({"--frobnicate"}, o, m), ParseResult::Error);
    EXPECT_TRUE(m.contains("frobnicate"));
}

TEST(Options, HelpAndVersionAreNotErrors)
{
    Options o;
    QString m;
    EXPECT_EQ(parse({"--help"}, o, m), ParseResult::Help);
    EXPECT_TRUE(m.contains("--connect"));
    EXPECT_TRUE(m.contains("Usage:"));
    EXPECT_EQ(parse({"--version"}, o, m), ParseResult::Version);
    EXPECT_TRUE(m.startsWith("radar-workbench "));
}
