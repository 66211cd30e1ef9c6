#pragma once
// Helpers for the driver's integration tests: an in-process server on a free loopback port and
// raw socket access for the tests that must misbehave.

#include "radarserver.h"
#include "syncclient.h"

#include <gtest/gtest.h>

#include <string>

namespace radar::test {

// The fake backend (closed-form tones, simulated motion), optionally unpaced.
inline server::ServerOptions fakeOptions(bool fast = true)
{
    server::ServerOptions o;
    o.backend = "fake";
    o.fast = fast;
    return o;
}

struct TestServer {
    explicit TestServer(server::ServerOptions o = fakeOptions())
    {
        o.host = "127.0.0.1";
        o.port = 0;
        o.quiet = true;
        options = o;
        srv = std::make_unique<server::RadarServer>(o);
        std::string error;
        started = srv->start(error);
        EXPECT_TRUE(started) << error;
    }
    std::string address() const { return "127.0.0.1:" + std::to_string(srv->port()); }
    client::SyncClient connect() const
    {
        client::SyncClient c;
        std::string error;
        EXPECT_TRUE(c.connect(address(), 5000, error)) << error;
        return c;
    }
    server::ServerOptions options;
    std::unique_ptr<server::RadarServer> srv;
    bool started = false;
};

// A raw TCP connection: write anything, read lines or blocks.
class RawConnection {
public:
    explicit RawConnection(uint16_t port);
    ~RawConnection();
    bool ok() const { return m_fd >= 0; }
    void write(const std::string &bytes);
    // One response: a text line (without LF) or a block's payload; empty + false on timeout/EOF.
    bool read(std::string &out, int timeoutMs = 5000);
    bool closedByPeer(int timeoutMs);
    void abortWithReset(); // close with SO_LINGER 0: the peer sees a reset, not a FIN
    int fd() const { return m_fd; }

private:
    bool fill(int timeoutMs);
    int m_fd = -1;
    std::string m_buf;
};

// The code of a `<code>,"<message>"` line; 1 when the line is not one.
int errorCode(const std::string &line);

// Query, command and frame with the failure reported by gtest; the error code a command or
// query gets (0 when it succeeds).
inline std::string q(client::SyncClient &c, const std::string &line)
{
    std::string answer, error;
    EXPECT_TRUE(c.query(line, answer, error)) << line << ": " << error;
    return answer;
}

inline void cmd(client::SyncClient &c, const std::string &line)
{
    std::string error;
    EXPECT_TRUE(c.command(line, error)) << line << ": " << error;
}

inline int cmdCode(client::SyncClient &c, const std::string &line)
{
    std::string error;
    if (c.command(line, error))
        return 0;
    return errorCode(error);
}

inline int queryCode(client::SyncClient &c, const std::string &line)
{
    std::string answer, error;
    if (c.query(line, answer, error))
        return 0;
    return errorCode(error);
}

inline Frame frame(client::SyncClient &c, const std::string &line)
{
    Frame f;
    std::string error;
    EXPECT_TRUE(c.queryFrame(line, f, error)) << line << ": " << error;
    return f;
}

} // namespace radar::test
