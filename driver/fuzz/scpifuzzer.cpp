// libFuzzer target: arbitrary bytes through the server's whole command path (framing, parsing,
// header resolution, parameters, execution against a fake-backend instrument, error queue)
// without the network. Whatever a client sends must never crash or hang the server.

#include "acquisitionengine.h"
#include "commandhandler.h"
#include "connection.h"
#include "fakebackend.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string_view>

namespace {

struct Instrument {
    Instrument()
        : engine(std::make_unique<radar::server::FakeBackend>(), true, 64)
    {
        shared.engine = &engine;
        shared.identity = "fuzz,Lambda-FAKE,0,0";
        shared.token = "";
        handler = std::make_unique<radar::server::CommandHandler>(shared);
    }
    radar::server::AcquisitionEngine engine; // never started: waits end at once below
    radar::server::ServerShared shared;
    std::unique_ptr<radar::server::CommandHandler> handler;
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static Instrument instrument;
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
        if (msg.overrun)
            continue;
        conn.path.clear();
        for (const auto &unit : radar::protocol::parseMessage(msg.text)) {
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
    // Keep the instrument's state from drifting into configurations no input can leave.
    instrument.engine.setConfig(radar::RadarConfig{});
    instrument.shared.lockHolder = 0;
    return 0;
}
