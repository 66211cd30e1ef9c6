// The program's exit codes and messages (docs/cli.md), run as a user would.
#include <QImage>
#include <QLocale>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <gtest/gtest.h>

namespace {
struct ProgramRun {
    int code = -1;
    QString out, err;
};

ProgramRun run(const QStringList &args, const QStringList &env = {})
{
    QProcess p;
    QProcessEnvironment e = QProcessEnvironment::systemEnvironment();
    e.insert("QT_QPA_PLATFORM", "offscreen");
    for (const QString &kv : env) {
        const auto parts = kv.split('=');
        if (parts.value(1).isEmpty())
            e.remove(parts[0]);
        else
            e.insert(parts[0], parts[1]);
    }
    QTemporaryDir home;
    e.insert("HOME", home.path());
    e.insert("XDG_CONFIG_HOME", home.path());
    e.insert("XDG_RUNTIME_DIR", home.path());
    p.setProcessEnvironment(e);
    p.start(QStringLiteral(RADAR_BINARY_DIR "/bin/radar-workbench"), args);
    p.waitForFinished(60000);
    return {p.exitCode(), QString::fromLocal8Bit(p.readAllStandardOutput()), QString::fromLocal8Bit(p.readAllStandardError())};
}
} // namespace

TEST(Cli, HelpAndVersionExitZero)
{
    const ProgramRun help = run({"--help"});
    EXPECT_EQ(help.code, 0);
    EXPECT_TRUE(help.out.contains("--screenshot"));
    const ProgramRun version = run({"--version"});
    EXPECT_EQ(version.code, 0);
    EXPECT_TRUE(version.out.startsWith("radar-workbench "));
}

TEST(Cli, BadUsageExitsTwoWithOneSentence)
{
    const ProgramRun r = run({"--lang", "klingon"});
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(r.err.startsWith("radar-workbench: --lang \"klingon\""));
    EXPECT_EQ(r.err.count('\n'), 1);
}

TEST(Cli, ATokenArgumentOrABadTokenFileExitsTwo)
{
    const ProgramRun token = run({"--connect", "127.0.0.1:5025", "--token", "secret"});
    EXPECT_EQ(token.code, 2);
    EXPECT_TRUE(token.err.contains("--token-file")) << token.err.toStdString();
    const ProgramRun missing = run({"--token-file", "/nonexistent/token"});
    EXPECT_EQ(missing.code, 2);
    EXPECT_TRUE(missing.err.startsWith("radar-workbench: --token-file")) << missing.err.toStdString();
}

TEST(Cli, BenchmarkFiguresUseAPointInACzechSession)
{
    // Scripts read these lines; a Czech session must not turn 58.3 into 58,3.
    const ProgramRun r = run({"--benchmark", "1"}, {"LANG=cs_CZ.UTF-8", "LC_ALL=cs_CZ.UTF-8"});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QRegularExpression figure("seconds=(\\S+) .*ingest_fps=(\\S+) ", QRegularExpression::DotMatchesEverythingOption);
    const auto m = figure.match(r.out);
    ASSERT_TRUE(m.hasMatch()) << r.out.toStdString();
    for (int i = 1; i <= 2; ++i) {
        bool ok = false;
        QLocale::c().toDouble(m.captured(i), &ok);
        EXPECT_TRUE(ok) << "not a C-locale number: " << m.captured(i).toStdString();
    }
}

TEST(Cli, NoDisplayIsSaidInWords)
{
    const ProgramRun r = run({}, {"QT_QPA_PLATFORM=", "DISPLAY=", "WAYLAND_DISPLAY="});
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(r.err.contains("no display")) << r.err.toStdString();
}

TEST(Cli, ScreenshotOfTheBuiltInSimulatorIsWritten)
{
    QTemporaryDir dir;
    const QString png = dir.filePath("shot.png");
    const ProgramRun r = run({"--screenshot", png, "--quit-after", "2"});
    EXPECT_EQ(r.code, 0) << r.err.toStdString();
    QImage image(png);
    EXPECT_FALSE(image.isNull());
    EXPECT_GT(image.width(), 600);
}
