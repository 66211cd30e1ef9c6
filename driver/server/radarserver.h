#pragma once
// The radar server as a library: what lambda-radard runs and what the workbench embeds for its
// built-in simulator. start() returns once the socket listens; everything runs on the server's
// own threads (acquisition, processing, network) until stop() or destruction.

#include <cstdint>
#include <memory>
#include <string>

namespace radar::server {

struct ServerOptions {
    std::string host = "127.0.0.1";
    uint16_t port = 5025;          // 0 picks a free port; port() tells which
    std::string backend = "sim";   // sim | spidev | replay | fake (a tone generator, for tests)
    std::string scenePath;         // sim: scene file; empty = resources/scenes/default.json or built-in
    std::string tokenFile;         // non-empty: connections must SYSTem:AUTHenticate first
    std::string recordingPath;     // replay backend
    bool fast = false;             // acquire as fast as possible instead of the module's pace
    bool simulatedTime = false;    // a frame's time advances by at least its frame period (a fast drive
                                   // follows its trajectory frame by frame, not by the wall clock)
    // With simulatedTime: acquisition waits for the slowest streaming reader (FETCh with
    // after_seq) once it is half a ring behind, so it gets every frame of a fast drive. A reader
    // that has not fetched for 3 s no longer holds it back. Off by default: then no client
    // ever slows acquisition (protocol.md).
    bool paceToReaders = false;
    std::string spiDevice = "/dev/spidev1.0"; // spidev backend
    std::size_t ringFrames = 2048;  // recent frames kept for FETCh ...
    std::size_t ringBytes = 64u << 20; // ... and at most this many bytes of them (oldest leave first)
    std::size_t maxClients = 64;
    std::size_t clientQueueBytes = 16u << 20; // a client whose unsent output exceeds this is dropped
    double stalledClientTimeoutS = 60.0; // ... and one whose answers wait this long with no byte read
    double authTimeoutS = 10.0;    // with a token: a connection not authenticated by then is closed
    bool quiet = false;            // no log lines on stderr
};

// What the server holds in memory, for tests and monitoring.
struct ServerStats {
    std::size_t outputCapBytes = 0;    // a connection's answers are produced only while fewer wait
    std::size_t peakOutputBytes = 0;   // the most unsent answer bytes one connection ever had
    std::size_t queuedOutputBytes = 0; // unsent answer bytes of all connections now
    std::size_t ringFrames = 0;
    std::size_t ringBytes = 0;
    std::size_t connections = 0;
    std::uint64_t acquisitions = 0;       // frames acquired since start
    std::uint64_t heldBackForReaders = 0; // acquisitions that waited for a slow reader (paceToReaders)
};

class ServerCore;

class RadarServer {
public:
    explicit RadarServer(ServerOptions options);
    ~RadarServer();
    RadarServer(const RadarServer &) = delete;
    RadarServer &operator=(const RadarServer &) = delete;

    // Opens the backend and the listening socket and starts the threads. False and a sentence
    // in `error` when anything fails (nothing is left running then).
    bool start(std::string &error);
    uint16_t port() const;
    std::string host() const;
    void stop();
    bool running() const;
    ServerStats stats() const;

private:
    ServerOptions m_options;
    std::unique_ptr<ServerCore> m_core;
};

} // namespace radar::server
