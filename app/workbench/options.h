#pragma once
// radar-workbench's command line (docs/cli.md), parsed without exiting so that bad
// usage gets exit code 2 and one clear sentence.

#include <QString>
#include <QStringList>

namespace radar::workbench {

struct Options {
    enum class Source { BuiltInSim, Connect, Replay };
    Source source = Source::BuiltInSim;
    QString host = QStringLiteral("127.0.0.1");
    quint16 port = 5025;
    QString scenePath;        // --sim
    QString replayPath;       // --replay
    QString tokenFile;        // --token-file
    QString token;            // the first line of --token-file; empty: ask when the server wants one
    QString language;         // --lang; empty = setting, then the system locale
    QString screenshotPath;   // --screenshot
    double quitAfterS = -1;   // --quit-after
    double benchmarkS = -1;   // --benchmark
    bool fast = false;        // --fast: the simulator as fast as it can, in simulated time
    bool map = false;         // --map (also --drive and --export-map): the live map view
    bool drive = false;       // --drive: SIMulation:DRIVe ON at once
    QString exportMapPrefix;  // --export-map: PREFIX.yaml, .pgm and .png when the program quits
    QString characterize;     // --characterize: open and start that wizard (app/wizards)
    QString characterizeArgs; // --characterize-args: its parameters as radar-characterize's options
};

enum class ParseResult { Run, Help, Version, Error };

// args[0] is the program name. On Error, `message` is the sentence for stderr; on Help and
// Version it is the text for stdout.
ParseResult parseOptions(const QStringList &args, Options &out, QString &message);

} // namespace radar::workbench
