#pragma once
// The network side of the server: one thread polling the listening socket, every connection
// and a wake-up descriptor the processing thread signals when a frame arrives. Commands run
// here in arrival order per connection; waits (FETCh, MEASure, *OPC?) park a connection
// without blocking the others. Output is queued per connection and written without blocking,
// so a slow client only ever fills its own queue.

#include "acquisitionengine.h"
#include "commandhandler.h"
#include "connection.h"
#include "radarserver.h"
#include "taskworker.h"

#include <atomic>
#include <map>
#include <memory>
#include <thread>

namespace radar::server {

class ServerCore {
public:
    explicit ServerCore(const ServerOptions &options);
    ~ServerCore();
    bool start(std::string &error);
    void stop();
    uint16_t port() const { return m_port; }
    std::string host() const { return m_host; }
    bool running() const { return m_running; }
    ServerStats stats() const;

    static constexpr std::size_t kInputHighWater = 1u << 20;  // stop reading a client with this much unparsed
    // ... or this much unsent; no further unit of it runs either, until its client read them
    static constexpr std::size_t kOutputHighWater = 1u << 20;

private:
    bool openListener(std::string &error);
    bool loadToken(std::string &error);
    void loop();
    void acceptClients();
    void readClient(Connection &conn);
    void pump(Connection &conn);
    void parseOffThread(Connection &conn, std::string message);
    void flush(Connection &conn);
    void closeConnection(std::uint64_t id, const char *why);
    void resumeWaits();
    void reportReaders();
    void noteOutput(const Connection &conn);
    void dropStalled(Connection &conn, double nowS);
    bool authPending(const Connection &conn) const;
    void closeUnauthenticated();
    int pollTimeoutMs() const;
    void wake();
    void log(const std::string &line) const;

    ServerOptions m_options;
    std::unique_ptr<AcquisitionEngine> m_engine;
    ServerShared m_shared;
    std::unique_ptr<CommandHandler> m_handler;
    std::unique_ptr<TaskWorker> m_tasks;
    std::map<std::uint64_t, std::unique_ptr<Connection>> m_connections;
    std::uint64_t m_nextId = 1;
    int m_listenFd = -1;
    int m_wakeFd = -1;
    uint16_t m_port = 0;
    std::string m_host;
    std::atomic<bool> m_running{false};
    std::atomic<bool> m_stopRequested{false};
    std::atomic<bool> m_wakePending{false};
    std::thread m_thread;
    std::atomic<std::size_t> m_peakOutputBytes{0};
    std::atomic<std::size_t> m_queuedOutputBytes{0};
    std::atomic<std::size_t> m_connectionCount{0};
};

} // namespace radar::server
