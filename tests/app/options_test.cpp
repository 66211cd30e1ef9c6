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

TEST(Options, TokenFileGivesItsFirstLineWithoutSurroundingWhiteSpace)
{
    QTemporaryFile f;
    ASSERT_TRUE(f.open());
    f.write("  tok-123 \t\r\nsecond line\n");
    f.flush();
    Options o;
    QString m;
    ASSERT_EQ(parse({"--connect", "127.0.0.1:5025", "--token-file", f.fileName()}, o, m), ParseResult::Run) << m.toStdString();
    EXPECT_EQ(o.token, "tok-123");
    EXPECT_EQ(o.tokenFile, f.fileName());
    EXPECT_EQ(parse({"--help"}, o, m), ParseResult::Help);
    EXPECT_TRUE(m.contains("--token-file"));
    EXPECT_FALSE(m.contains("--token ")) << "no token on the command line";
}

TEST(Options, AMissingOrEmptyTokenFileIsAUsageError)
{
    Options o;
    QString m;
    EXPECT_EQ(parse({"--token-file", "/nonexistent/token"}, o, m), ParseResult::Error);
    EXPECT_TRUE(m.contains("--token-file") && m.contains("/nonexistent/token")) << m.toStdString();
    QTemporaryFile blank;
    ASSERT_TRUE(blank.open());
    blank.write(" \t\n");
    blank.flush();
    EXPECT_EQ(parse({"--token-file", blank.fileName()}, o, m), ParseResult::Error);
    EXPECT_TRUE(m.contains("empty")) << m.toStdString();
    EXPECT_EQ(parse({"--token-file", "/tmp"}, o, m), ParseResult::Error) << "a folder is not a token file";
}

TEST(Options, ATokenOnTheCommandLineIsRefusedPointingToTokenFile)
{
    for (const QStringList &args : {QStringList{"--token", "secret"}, QStringList{"--token=secret"},
                                    QStringList{"--connect", "127.0.0.1:5025", "--token", "secret"}}) {
        Options o;
        QString m;
        EXPECT_EQ(parse(args, o, m), ParseResult::Error) << args.join(' ').toStdString();
        EXPECT_TRUE(m.contains("--token-file")) << m.toStdString();
        EXPECT_TRUE(o.token.isEmpty());
    }
}
