#pragma once
// One of the soak's clients, on its own thread until a deadline. Roles:
//  KeepUp     fetches every frame with after_seq, 8 requests in flight: must see no seq gap.
//  Slow       fetches spectra with after_seq but reads one answer every 150 ms, many requests
//             in flight, so the server holds its output and the client falls behind the ring.
//  Vanishing  sends a burst of fetches, reads a few answers and disconnects mid-stream (unread
//             answers: the peer sees a reset), half of the time in the middle of a command;
//             then reconnects.
//  Poller     queries identity, configuration, errors and the newest frame, ten times a second.
//  Configurer changes the configuration every 1.5 s (CONF:ALL and single CONFigure commands).

#include "syncclient.h"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <thread>

namespace radar::soak {

// `text` as an IEEE 488.2 definite-length block, #<d><len><text>.
std::string scpiBlock(const std::string &text);

enum class ClientRole { KeepUp, Slow, Vanishing, Poller, Configurer };

struct ClientStats {
    std::uint64_t frames = 0;      // frames received
    std::uint64_t missed = 0;      // frames skipped (seq gaps)
    std::uint64_t timeouts = 0;    // fetches answered -230
    std::uint64_t reconnects = 0;
    std::uint64_t changes = 0;     // configuration changes accepted
    std::string failure;           // first thing that went wrong, empty when none
};

class SoakClient {
public:
    using Clock = std::chrono::steady_clock;
    SoakClient(std::string address, ClientRole role, int index);
    ~SoakClient();
    SoakClient(const SoakClient &) = delete;
    SoakClient &operator=(const SoakClient &) = delete;

    void start(Clock::time_point until);
    void join();
    ClientRole role() const { return m_role; }
    std::string name() const;
    // Valid after join().
    const ClientStats &stats() const { return m_stats; }

private:
    void run();
    bool connect(client::SyncClient &c);
    bool keepUp();
    bool slow();
    bool vanish();
    bool poll();
    bool configure();
    bool fetchLoop(client::SyncClient &c, const char *header, int depth, std::chrono::milliseconds pause);
    bool readFetch(client::SyncClient &c, std::uint64_t &seq, bool &gotFrame);
    bool fail(const std::string &what);
    bool timeLeft() const { return Clock::now() < m_until; }

    std::string m_address;
    ClientRole m_role;
    int m_index;
    Clock::time_point m_until;
    std::thread m_thread;
    ClientStats m_stats;
};

} // namespace radar::soak
