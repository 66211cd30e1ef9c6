#pragma once
// Executes SCPI program units against the instrument (protocol.md): the table of every header
// with its query and command forms, authentication and lock checks, and the waits of FETCh,
// MEASure and *OPC?. Runs on the network thread only.

#include "acquisitionengine.h"
#include "commandtable.h"
#include "connection.h"
#include "taskworker.h"

#include <functional>
#include <string>
#include <vector>

namespace radar::server {

struct ServerShared {
    AcquisitionEngine *engine = nullptr;
    std::string token;            // empty: no authentication
    std::uint64_t lockHolder = 0; // connection id, 0 = free
    std::string identity;         // the *IDN? answer
    std::function<void(const std::string &)> log;
    TaskWorker *tasks = nullptr;  // slow jobs off the network thread; null: run them in place
};

class CommandHandler {
public:
    explicit CommandHandler(ServerShared &shared);

    void execute(Connection &conn, const protocol::ProgramUnit &unit);
    // The same, with the unit the handler's to consume (a 4 MiB scene is moved on, not copied).
    void execute(Connection &conn, protocol::ProgramUnit &&unit);
    // Finishes the connection's wait when its data is there or its deadline passed; true then.
    bool resume(Connection &conn, double nowS);
    std::vector<std::string> headers() const;

    static constexpr double kFetchTimeoutS = 2.0;
    static constexpr int kMaxWrongTokens = 3;

private:
    enum class Guard { None, Config, Acquisition, Motion, Simulation };
    using Handler = std::function<protocol::ScpiError(Connection &, protocol::ProgramUnit &)>;
    struct Entry {
        std::string pattern;
        Handler query;
        Handler command;
        Guard guard = Guard::None;
        bool beforeAuth = false;
    };

    void add(std::string pattern, Handler query, Handler command, Guard guard = Guard::None, bool beforeAuth = false);
    void addCommon();
    void addSystem();
    void addConfig();
    void addConfigField(const std::string &pattern, std::function<std::string(const RadarConfig &)> get,
                        std::function<protocol::ScpiError(RadarConfig &, const protocol::Parameter &)> set);
    void addMeasurement();
    void addMotion();
    void addSimulation();

    protocol::ScpiError setAll(const protocol::ProgramUnit &unit);
    protocol::ScpiError configOfQuery(const protocol::ProgramUnit &unit, RadarConfig &config, std::uint32_t &id) const;
    protocol::ScpiError changeConfig(const std::function<protocol::ScpiError(RadarConfig &)> &change);
    protocol::ScpiError startFetch(Connection &conn, const protocol::ProgramUnit &unit, FrameData data);
    protocol::ScpiError startMeasure(Connection &conn, const protocol::ProgramUnit &unit, FrameData data);
    protocol::ScpiError startTask(Connection &conn, const protocol::ProgramUnit &unit, TaskWorker::Job job);
    protocol::ScpiError wrongToken(Connection &conn);
    protocol::ScpiError needMotion() const;
    protocol::ScpiError needSimulation() const;
    protocol::ScpiError moveAxis(const protocol::ProgramUnit &unit, int axis, const char *name);
    bool answerFrame(Connection &conn, const RingEntry &entry, FrameData data);

    ServerShared &m_shared;
    AcquisitionEngine &m_engine;
    protocol::CommandTable m_table;
    std::vector<Entry> m_entries;
};

} // namespace radar::server
