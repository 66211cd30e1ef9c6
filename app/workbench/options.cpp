#include "options.h"

#include "connectionmodel.h"

#include "radar/version.h"

#include <QCommandLineParser>
#include <QDir>
#include <QFile>
#include <QFileInfo>

namespace radar::workbench {
namespace {
bool parseSeconds(const QString &text, const char *option, double &out, QString &message)
{
    bool ok = false;
    const double v = text.toDouble(&ok);
    if (!ok || v <= 0 || v > 86400) {
        message = QStringLiteral("--%1 \"%2\" is not allowed; give a number of seconds above 0 and up to 86400")
                      .arg(QLatin1String(option), text);
        return false;
    }
    out = v;
    return true;
}

// The server's rule: the token is the file's first line without surrounding white space.
bool readTokenFile(const QString &path, QString &token, QString &message)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        message = QStringLiteral("--token-file: cannot read \"%1\" (%2)").arg(path, f.errorString());
        return false;
    }
    token = QString::fromUtf8(f.readLine()).trimmed();
    if (token.isEmpty()) {
        message = QStringLiteral("--token-file: the first line of \"%1\" is empty; it must hold the token").arg(path);
        return false;
    }
    return true;
}

// A token on the command line is visible to every user through ps: refuse it outright.
bool hasTokenArgument(const QStringList &args)
{
    for (qsizetype i = 1; i < args.size(); ++i) {
        const QString &a = args[i];
        if (a == QLatin1String("--"))
            return false;
        if (a == QLatin1String("--token") || a == QLatin1String("-token") || a.startsWith(QLatin1String("--token=")))
            return true;
    }
    return false;
}
} // namespace

ParseResult parseOptions(const QStringList &args, Options &out, QString &message)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral("FMCW radar workbench for the IGEP Radar Lambda. Without a source option "
                                               "it starts the built-in simulated radar and shows live plots."));
    const QCommandLineOption help({QStringLiteral("h"), QStringLiteral("help")}, QStringLiteral("Show this help and exit."));
    const QCommandLineOption version(QStringLiteral("version"), QStringLiteral("Show the version and exit."));
    const QCommandLineOption connect(QStringLiteral("connect"), QStringLiteral("Connect to a radar server."), QStringLiteral("HOST:PORT"));
    const QCommandLineOption sim(QStringLiteral("sim"), QStringLiteral("Built-in simulator with this scene."), QStringLiteral("SCENE.json"));
    const QCommandLineOption replay(QStringLiteral("replay"), QStringLiteral("Open a recording instead of a live source."), QStringLiteral("FILE"));
    const QCommandLineOption tokenFile(QStringLiteral("token-file"), QStringLiteral("Read the token for a server started with --token-file from the first line of FILE (without it the workbench asks when the server wants one)."), QStringLiteral("FILE"));
    const QCommandLineOption lang(QStringLiteral("lang"), QStringLiteral("User-interface language: en or cs."), QStringLiteral("CODE"));
    const QCommandLineOption shot(QStringLiteral("screenshot"), QStringLiteral("Save a screenshot of the main window (with --quit-after)."), QStringLiteral("FILE.png"));
    const QCommandLineOption quit(QStringLiteral("quit-after"), QStringLiteral("Quit after this many seconds."), QStringLiteral("SECONDS"));
    const QCommandLineOption bench(QStringLiteral("benchmark"), QStringLiteral("Measure paint rate, ingest rate and CPU use with the simulator as fast as it can for this many seconds, print them and quit."), QStringLiteral("SECONDS"));
    const QCommandLineOption fast(QStringLiteral("fast"), QStringLiteral("Run the built-in simulator as fast as it can instead of the module's pace, in simulated time (a drive's trajectory advances with the frames, not with the wall clock)."));
    const QCommandLineOption map(QStringLiteral("map"), QStringLiteral("Show the live map, fed by the core mapping engine from the frames' poses."));
    const QCommandLineOption drive(QStringLiteral("drive"), QStringLiteral("Start the simulated scene's trajectory at once (SIMulation:DRIVe ON); implies --map."));
    const QCommandLineOption exportMap(QStringLiteral("export-map"), QStringLiteral("When the program quits, write the live map as radar-map does: PREFIX.yaml, PREFIX.pgm and PREFIX.png."), QStringLiteral("PREFIX"));
    const QCommandLineOption characterize(QStringLiteral("characterize"), QStringLiteral("Open that characterization wizard and start it with its defaults: beam, range, materials or visibility."), QStringLiteral("PROCEDURE"));
    const QCommandLineOption characterizeArgs(QStringLiteral("characterize-args"), QStringLiteral("The wizard's parameters in radar-characterize's option names, e.g. \"--pan -30:30:2 --tilt 0\"."), QStringLiteral("OPTIONS"));
    for (const auto &o : {help, version, connect, sim, replay, tokenFile, lang, shot, quit, bench, fast, map, drive, exportMap, characterize, characterizeArgs})
        p.addOption(o);
    if (hasTokenArgument(args)) {
        message = QStringLiteral("--token is not accepted: a token on the command line is visible to every user (ps); "
                                 "put it in a file readable only by you and give --token-file FILE");
        return ParseResult::Error;
    }
    // Qt's own options (-platform, -style) are taken by QApplication before we get here.
    if (!p.parse(args)) {
        QString text = p.errorText();
        if (text.endsWith(QLatin1Char('.')))
            text.chop(1);
        message = text + QStringLiteral("; see --help");
        return ParseResult::Error;
    }
    if (p.isSet(help)) {
        message = p.helpText().replace(QStringLiteral("<executable_name>"), QStringLiteral("radar-workbench"));
        return ParseResult::Help;
    }
    if (p.isSet(version)) {
        message = QStringLiteral("radar-workbench %1\n").arg(QLatin1String(radar::kVersion));
        return ParseResult::Version;
    }
    if (!p.positionalArguments().isEmpty()) {
        message = QStringLiteral("unexpected argument \"%1\"; radar-workbench takes only options, see --help").arg(p.positionalArguments().first());
        return ParseResult::Error;
    }
    const int sources = int(p.isSet(connect)) + int(p.isSet(sim)) + int(p.isSet(replay));
    if (sources > 1) {
        message = QStringLiteral("--connect, --sim and --replay exclude each other; give at most one");
        return ParseResult::Error;
    }
    if (p.isSet(connect)) {
        QString error;
        if (!widgets::ConnectionModel::parseAddress(p.value(connect), out.host, out.port, error)) {
            message = QStringLiteral("--connect: ") + error;
            return ParseResult::Error;
        }
        out.source = Options::Source::Connect;
    }
    if (p.isSet(sim)) {
        out.scenePath = p.value(sim);
        if (!QFileInfo(out.scenePath).isReadable()) {
            message = QStringLiteral("--sim: cannot read the scene file \"%1\"").arg(out.scenePath);
            return ParseResult::Error;
        }
    }
    if (p.isSet(replay)) {
        out.replayPath = p.value(replay);
        if (!QFileInfo(out.replayPath).isReadable()) {
            message = QStringLiteral("--replay: cannot read the recording \"%1\"").arg(out.replayPath);
            return ParseResult::Error;
        }
        out.source = Options::Source::Replay;
    }
    if (p.isSet(tokenFile)) {
        out.tokenFile = p.value(tokenFile);
        if (!readTokenFile(out.tokenFile, out.token, message))
            return ParseResult::Error;
    }
    if (p.isSet(lang)) {
        out.language = p.value(lang).toLower();
        if (out.language != QLatin1String("en") && out.language != QLatin1String("cs")) {
            message = QStringLiteral("--lang \"%1\" is not available; use en or cs").arg(p.value(lang));
            return ParseResult::Error;
        }
    }
    if (p.isSet(quit) && !parseSeconds(p.value(quit), "quit-after", out.quitAfterS, message))
        return ParseResult::Error;
    if (p.isSet(bench) && !parseSeconds(p.value(bench), "benchmark", out.benchmarkS, message))
        return ParseResult::Error;
    if (p.isSet(shot)) {
        out.screenshotPath = p.value(shot);
        if (!out.screenshotPath.endsWith(QLatin1String(".png"), Qt::CaseInsensitive)) {
            message = QStringLiteral("--screenshot \"%1\" must name a .png file").arg(out.screenshotPath);
            return ParseResult::Error;
        }
        if (out.quitAfterS < 0) {
            message = QStringLiteral("--screenshot needs --quit-after SECONDS: when to take it");
            return ParseResult::Error;
        }
    }
    out.fast = p.isSet(fast) || out.benchmarkS > 0;
    out.characterize = p.value(characterize);
    out.characterizeArgs = p.value(characterizeArgs);
    if (p.isSet(characterize) && !QStringList{"beam", "range", "materials", "visibility"}.contains(out.characterize)) {
        message = QStringLiteral("--characterize \"%1\" is not a procedure; use beam, range, materials or visibility").arg(out.characterize);
        return ParseResult::Error;
    }
    if (p.isSet(characterizeArgs) && !p.isSet(characterize)) {
        message = QStringLiteral("--characterize-args needs --characterize PROCEDURE");
        return ParseResult::Error;
    }
    out.drive = p.isSet(drive);
    if (out.drive && out.source == Options::Source::Replay) {
        message = QStringLiteral("--drive starts a simulated drive; a --replay plays its recorded poses instead, use --map with it");
        return ParseResult::Error;
    }
    if (p.isSet(exportMap)) {
        out.exportMapPrefix = p.value(exportMap);
        const QFileInfo prefix(out.exportMapPrefix);
        if (out.exportMapPrefix.isEmpty() || prefix.fileName().isEmpty()) {
            message = QStringLiteral("--export-map \"%1\" needs a file prefix such as maps/hall (PREFIX.yaml, .pgm and .png are written)")
                          .arg(out.exportMapPrefix);
            return ParseResult::Error;
        }
        if (!prefix.absoluteDir().exists()) {
            message = QStringLiteral("--export-map: the folder %1 does not exist").arg(prefix.absolutePath());
            return ParseResult::Error;
        }
    }
    out.map = p.isSet(map) || out.drive || !out.exportMapPrefix.isEmpty();
    return ParseResult::Run;
}

} // namespace radar::workbench
