// libFuzzer target: arbitrary bytes through the server's whole command path (framing, parsing,
// header resolution, parameters, execution against an instrument, error queue) without the
// network. Whatever a client sends must never crash or hang the server.
// Built twice: scpi_fuzzer against the fake backend, scpisim_fuzzer (RADAR_FUZZ_SIM) against the
// simulator, so SIMulation:SCENe blocks reach the scene parser. The acquisition threads never
// run: no frame is produced, waits are ended at once, nothing sleeps.

#include "acquisitionengine.h"
#include "commandhandler.h"
#include "connection.h"
#include "fakebackend.h"
#include "simbackend.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>

namespace {

std::unique_ptr<radar::server::Backend> makeFuzzBackend()
{
#ifdef RADAR_FUZZ_SIM
    // No scene file: the built-in scene, so the run needs nothing outside the build.
    auto sim = std::make_unique<radar::server::SimBackend>(std::string(), std::string());
    std::string error;
    if (!sim->open(error)) {
        std::fprintf(stderr, "scpisim_fuzzer: sim backend does not open: %s\n", error.c_str());
        std::abort();
    }
    return sim;
#else
    return std::make_unique<radar::server::FakeBackend>();
#endif
}

// A fresh instrument for every input, so a crash reproduces from its one input file alone.
struct Instrument {
    Instrument()
        : engine(makeFuzzBackend(), true, 64)
    {
        shared.engine = &engine;
        shared.identity = "fuzz,Lambda-FUZZ,0,0";
        shared.token = "";
        handler = std::make_unique<radar::server::CommandHandler>(shared);
    }
    radar::server::AcquisitionEngine engine; // never started
    radar::server::ServerShared shared;
    std::unique_ptr<radar::server::CommandHandler> handler;
};

void executeMessage(Instrument &instrument, radar::server::Connection &conn, const std::string &text)
{
    conn.path.clear();
    for (const auto &unit : radar::protocol::parseMessage(text)) {
        instrument.handler->execute(conn, unit);
        // Nothing acquires here: let any wait time out at once, as it would after its deadline.
        if (conn.wait.kind != radar::server::Wait::Kind::None) {
            conn.wait.deadlineS = -1;
            instrument.handler->resume(conn, 1.0e9);
        }
    }
    conn.output.clear();
    conn.outputBytes = 0;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    Instrument instrument;
    radar::server::Connection conn;
    conn.id = 1;
    std::string_view rest(reinterpret_cast<const char *>(data), size);
    while (!rest.empty()) {
        std::size_t used = 0;
        radar::protocol::FramedMessage msg;
        bool got = conn.framer.next(rest, used, msg);
        rest.remove_prefix(used);
        if (!got)
            break;
        if (!msg.overrun)
            executeMessage(instrument, conn, msg.text);
    }
    return 0;
}
