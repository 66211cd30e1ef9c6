// The program's exit codes and messages (docs/cli.md), run as a user would.
#include <QImage>
#include <QProcess>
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
