// lambda-radard: the radar server (cli.md). Prints "listening on HOST:PORT" when ready, ends
// cleanly with exit 0 on SIGINT/SIGTERM, 1 on a runtime failure, 2 on bad usage.

#include "listenpolicy.h"
#include "radarserver.h"

#include "radar/version.h"

#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <pthread.h>
#include <string>

namespace {

const char *kUsage =
    "usage: lambda-radard [--backend sim|spidev|replay|fake] [--scene FILE] [--recording FILE]\n"
    "                     [--listen HOST:PORT]\n"
    "                     [--token-file FILE] [--fast [--pace-to-readers]] [--spi-device DEV] [--quiet]\n"
    "  --backend B       front end: sim (simulator, default), spidev (Orion over Linux spidev),\n"
    "                    replay (a recording, needs --recording), fake (closed-form tones, for tests)\n"
    "  --scene FILE      sim: scene JSON (default resources/scenes/default.json, else built-in)\n"
    "  --listen H:P      listen address (default 127.0.0.1:5025; port 0 picks a free port)\n"
    "  --token-file F    require SYSTem:AUTHenticate \"<first line of F>\" on every connection\n"
    "  --recording FILE  replay: the recording to serve (looped, with its own configuration)\n"
    "  --fast            acquire as fast as possible instead of the module's pace, in simulated\n"
    "                    time (a simulated drive follows its trajectory frame by frame)\n"
    "  --pace-to-readers with --fast: acquisition waits for the slowest client fetching with\n"
    "                    after_seq once it is half a ring behind, so it misses no frame (a client\n"
    "                    that stops fetching for 3 s no longer holds it back)\n"
    "  --spi-device DEV  spidev: the DDS device (default /dev/spidev1.0; the ADC is DEV's .1)\n"
    "  --quiet           no log lines on stderr\n"
    "  --require-token-off-loopback  refuse to start on an address other than loopback without\n"
    "                    --token-file (the service lambda-radard.service passes it)\n"
    "  --help, --version\n";

int usageError(const std::string &what)
{
    std::cerr << "lambda-radard: " << what << "; see lambda-radard --help" << std::endl;
    return 2;
}

bool parseListen(const std::string &text, radar::server::ServerOptions &o, std::string &error)
{
    auto colon = text.rfind(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) {
        error = "--listen needs HOST:PORT, got \"" + text + "\"";
        return false;
    }
    std::string host = text.substr(0, colon);
    if (host.size() > 2 && host.front() == '[' && host.back() == ']')
        host = host.substr(1, host.size() - 2);
    std::string port = text.substr(colon + 1);
    if (port.find_first_not_of("0123456789") != std::string::npos || port.size() > 5 || std::stoi(port) > 65535) {
        error = "--listen port must be a number from 0 to 65535, got \"" + port + "\"";
        return false;
    }
    o.host = host;
    o.port = static_cast<uint16_t>(std::stoi(port));
    return true;
}

} // namespace

int main(int argc, char **argv)
{
    radar::server::ServerOptions options;
    bool requireToken = false;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto value = [&](std::string &out) {
            if (i + 1 >= argc)
                return false;
            out = argv[++i];
            return true;
        };
        std::string v;
        if (a == "--help" || a == "-h") {
            std::cout << kUsage;
            return 0;
        } else if (a == "--version") {
            std::cout << "lambda-radard " << radar::kVersion << std::endl;
            return 0;
        } else if (a == "--backend") {
            if (!value(options.backend))
                return usageError("--backend needs a value (sim, spidev or fake)");
            if (options.backend != "sim" && options.backend != "spidev" && options.backend != "fake" && options.backend != "replay")
                return usageError("unknown backend \"" + options.backend + "\"; use sim, spidev, replay or fake");
        } else if (a == "--scene") {
            if (!value(options.scenePath))
                return usageError("--scene needs a file name");
        } else if (a == "--listen") {
            std::string error;
            if (!value(v))
                return usageError("--listen needs HOST:PORT");
            if (!parseListen(v, options, error))
                return usageError(error);
        } else if (a == "--token-file") {
            if (!value(options.tokenFile))
                return usageError("--token-file needs a file name");
        } else if (a == "--recording") {
            if (!value(options.recordingPath))
                return usageError("--recording needs a file name");
        } else if (a == "--spi-device") {
            if (!value(options.spiDevice))
                return usageError("--spi-device needs a device path");
        } else if (a == "--fast") {
            options.fast = true;
            options.simulatedTime = true;
        } else if (a == "--pace-to-readers") {
            options.paceToReaders = true;
        } else if (a == "--quiet") {
            options.quiet = true;
        } else if (a == "--require-token-off-loopback") {
            requireToken = true;
        } else {
            return usageError("unknown option \"" + a + "\"");
        }
    }
    if (!options.scenePath.empty() && options.backend != "sim")
        return usageError("--scene only applies to --backend sim");
    if (options.paceToReaders && !options.fast)
        return usageError("--pace-to-readers needs --fast (at the module's pace no client holds acquisition back)");
    if (options.backend == "replay" && options.recordingPath.empty())
        return usageError("--backend replay needs --recording FILE");
    if (!options.recordingPath.empty() && options.backend != "replay")
        return usageError("--recording only applies to --backend replay");
    if (requireToken) {
        // One line, so the journal says at once why the service did not start.
        const std::string refusal = radar::server::openListenRefusal(options.host, options.port, options.tokenFile);
        if (!refusal.empty()) {
            std::cerr << "lambda-radard: " << refusal << std::endl;
            return 2;
        }
    }

    // Block the signals in every thread; main waits for them synchronously.
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::signal(SIGPIPE, SIG_IGN);

    radar::server::RadarServer server(options);
    std::string error;
    if (!server.start(error)) {
        std::cerr << "lambda-radard: " << error << std::endl;
        return 1;
    }
    std::string host = options.host.find(':') != std::string::npos ? "[" + options.host + "]" : options.host;
    std::cout << "listening on " << host << ":" << server.port() << std::endl;
    int sig = 0;
    sigwait(&set, &sig);
    if (!options.quiet)
        std::cerr << "lambda-radard: " << (sig == SIGINT ? "SIGINT" : "SIGTERM") << ", stopping" << std::endl;
    server.stop();
    return 0;
}
