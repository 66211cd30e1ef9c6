// radar-record --connect HOST:PORT --out FILE [--frames N | --seconds S] [--kind if|spectrum]
// (cli.md): continuous acquisition into a recording (docs/recording-format.md). Progress on
// stderr; the last line on stdout says how many frames were written and missed (seq gaps).
// Exit 0 on success, 1 on a runtime failure, 2 on bad usage; one sentence per failure.
// SIGINT/SIGTERM end the recording cleanly (everything received is committed).

#include "recordsession.h"

#include "radar/version.h"
#include "numbertext.h"
#include "recorder.h"
#include "stopsignal.h"
#include "syncclient.h"
#include "syncdevices.h"
#include "tokenfile.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace {

constexpr const char *kUsage =
    "Usage: radar-record --connect HOST:PORT --out FILE [--frames N | --seconds S] [--kind if|spectrum]\n"
    "Records the radar server's continuous acquisition into FILE (docs/recording-format.md).\n"
    "  --connect HOST:PORT  the radar server (lambda-radard)\n"
    "  --out FILE           the new recording; an existing file is never overwritten\n"
    "  --frames N           stop after N frames\n"
    "  --seconds S          stop after S seconds (default: until Ctrl-C / SIGTERM)\n"
    "  --kind if|spectrum   raw IF captures (default) or processed spectra\n"
    "  --token-file FILE    authenticate with the token in FILE's first line\n"
    "  --note TEXT          store TEXT as an annotation at the start\n"
    "  --quiet              no progress lines\n"
    "  --help, --version\n";

int usageError(const std::string &message)
{
    std::fprintf(stderr, "radar-record: %s (see radar-record --help)\n", message.c_str());
    return 2;
}

int failure(const std::string &message)
{
    std::fprintf(stderr, "radar-record: %s\n", message.c_str());
    return 1;
}

struct Options {
    std::string connect, out, kind = "if", tokenFile, note;
    std::uint64_t frames = 0;
    double seconds = 0;
    bool quiet = false;
};

bool parsePositive(const std::string &text, double &value)
{
    // The C locale's decimal point whatever the environment says (numbertext.h).
    return radar::parseNumber(text, value) && value > 0 && value < 1e9;
}

// 0 on success, else the exit code after printing the reason.
int parseArguments(int argc, char **argv, Options &o)
{
    bool haveFrames = false, haveSeconds = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            std::exit(0);
        }
        if (a == "--version") {
            std::printf("radar-record %s\n", radar::kVersion);
            std::exit(0);
        }
        if (a == "--quiet") {
            o.quiet = true;
            continue;
        }
        const bool takesValue = a == "--connect" || a == "--out" || a == "--frames" || a == "--seconds" ||
                                a == "--kind" || a == "--token-file" || a == "--note";
        if (!takesValue)
            return usageError("unknown option '" + a + "'");
        if (i + 1 >= argc)
            return usageError(a + " needs a value");
        const std::string v = argv[++i];
        double number = 0;
        if (a == "--connect")
            o.connect = v;
        else if (a == "--out")
            o.out = v;
        else if (a == "--kind")
            o.kind = v;
        else if (a == "--token-file")
            o.tokenFile = v;
        else if (a == "--note")
            o.note = v;
        else if (a == "--frames") {
            if (!parsePositive(v, number) || number != static_cast<double>(static_cast<std::uint64_t>(number)))
                return usageError("--frames needs a whole number of frames > 0, got '" + v + "'");
            o.frames = static_cast<std::uint64_t>(number);
            haveFrames = true;
        } else {
            if (!parsePositive(v, number))
                return usageError("--seconds needs a number of seconds > 0, got '" + v + "'");
            o.seconds = number;
            haveSeconds = true;
        }
    }
    if (o.connect.empty())
        return usageError("missing --connect HOST:PORT");
    if (o.out.empty())
        return usageError("missing --out FILE");
    if (haveFrames && haveSeconds)
        return usageError("--frames and --seconds exclude each other; give one");
    if (o.kind != "if" && o.kind != "spectrum")
        return usageError("--kind must be if or spectrum, got '" + o.kind + "'");
    std::string host, error;
    std::uint16_t port = 0;
    if (!radar::client::splitHostPort(o.connect, host, port, error))
        return usageError("--connect: " + error);
    return 0;
}

bool authenticate(radar::client::SyncClient &client, const std::string &tokenFile, std::string &error)
{
    std::string token;
    return tokenFile.empty() || (radar::cli::readTokenFile(tokenFile, token, error) && radar::client::SyncDevices(client).authenticate(token, error));
}

radar::recording::SessionInfo sessionFor(radar::client::SyncClient &client, const Options &o, const std::string &idn)
{
    radar::recording::SessionInfo s;
    s.idn = idn;
    s.source = "tcp://" + o.connect;
    std::string scene, error;
    // A simulated server knows its scene's name (the protocol does not hand out the scene itself).
    if (idn.find("SIM") != std::string::npos && client.query("SIM:SCEN?", scene, error))
        s.sceneJson = nlohmann::json{{"name", scene}}.dump();
    return s;
}

} // namespace

int main(int argc, char **argv)
{
    Options o;
    if (const int code = parseArguments(argc, argv, o))
        return code;
    std::error_code ec;
    if (std::filesystem::exists(o.out, ec))
        return failure(o.out + " already exists; a recording is never overwritten, choose another name");
    radar::cli::startStopSignalThread();

    radar::client::SyncClient client;
    std::string error, idn;
    if (!client.connect(o.connect, 5000, error))
        return failure(error);
    if (!client.query("*IDN?", idn, error) || !authenticate(client, o.tokenFile, error))
        return failure("the server at " + o.connect + " did not answer as a radar server: " + error);

    radar::recording::Recorder recorder;
    if (!recorder.create(o.out, sessionFor(client, o, idn)))
        return failure(recorder.lastError());
    if (!o.note.empty())
        recorder.addAnnotation({0, "note", o.note, -1});

    radar::record::RecordSession session(client, recorder, radar::cli::stopFlag());
    const bool tty = ::isatty(STDERR_FILENO);
    if (!o.quiet)
        session.setProgress([tty](std::uint64_t written, std::uint64_t missed, double seconds) {
            std::fprintf(stderr, "%s%llu frames written, %llu missed, %.1f s%s", tty ? "\r" : "",
                         static_cast<unsigned long long>(written), static_cast<unsigned long long>(missed), seconds,
                         tty ? "" : "\n");
        });
    radar::record::RecordLimits limits;
    limits.frames = o.frames;
    limits.seconds = o.seconds;
    limits.spectrum = o.kind == "spectrum";
    const bool ok = session.run(limits);
    session.restoreAcquisition();
    client.close();
    const bool closed = recorder.close();
    if (!o.quiet && tty)
        std::fputc('\n', stderr);
    std::printf("frames written %llu, frames missed %llu\n",
                static_cast<unsigned long long>(recorder.framesCommitted()),
                static_cast<unsigned long long>(recorder.framesMissed()));
    std::fflush(stdout);
    if (!ok)
        return failure(session.error() + "; " + o.out + " keeps the " + std::to_string(recorder.framesCommitted()) +
                       " frames recorded before");
    if (!closed)
        return failure(recorder.error());
    return 0;
}
