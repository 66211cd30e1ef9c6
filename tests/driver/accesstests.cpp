// Access control (protocol.md, Access; issue 11): unauthenticated connections are closed after
// the timeout, three wrong tokens close a connection and are logged once, the token comparison
// does not exit early, and the lock protects INITiate but not POSE.
#include "testserver.h"

#include "constanttime.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <sstream>

using namespace radar;
using namespace radar::test;

namespace {

const char *const kToken = "s3cret-token";

std::string writeTokenFile()
{
    std::string path = std::string(RADAR_BINARY_DIR) + "/access-test-token.txt";
    std::ofstream(path) << kToken << "\n";
    return path;
}

server::ServerOptions tokenOptions(double authTimeoutS = 10.0)
{
    auto o = fakeOptions();
    o.tokenFile = writeTokenFile();
    o.authTimeoutS = authTimeoutS;
    return o;
}

// Captures what the server logs on stderr while it runs (its log lines go to std::cerr).
class LoggingServer {
public:
    explicit LoggingServer(server::ServerOptions o)
    {
        m_old = std::cerr.rdbuf(m_log.rdbuf());
        o.host = "127.0.0.1";
        o.port = 0;
        o.quiet = false;
        m_srv = std::make_unique<server::RadarServer>(o);
        std::string error;
        EXPECT_TRUE(m_srv->start(error)) << error;
    }
    ~LoggingServer() { stopAndRestore(); }
    uint16_t port() const { return m_srv->port(); }
    // Stops the server (no more log lines can come) and returns its log.
    std::string stopAndRestore()
    {
        if (m_srv) {
            m_srv->stop();
            m_srv.reset();
            std::cerr.rdbuf(m_old);
        }
        return m_log.str();
    }

private:
    std::ostringstream m_log;
    std::streambuf *m_old = nullptr;
    std::unique_ptr<server::RadarServer> m_srv;
};

std::size_t count(const std::string &text, const std::string &what)
{
    std::size_t n = 0;
    for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1))
        ++n;
    return n;
}

} // namespace

TEST(Access, UnauthenticatedConnectionIsClosedAfterTheTimeout)
{
    TestServer s(tokenOptions(0.3));
    RawConnection idle(s.srv->port());
    RawConnection authed(s.srv->port());
    authed.write(std::string("SYST:AUTH \"") + kToken + "\"\n");
    EXPECT_TRUE(idle.closedByPeer(5000)) << "not authenticated within 0.3 s: closed";
    authed.write("*IDN?\n");
    std::string line;
    ASSERT_TRUE(authed.read(line)) << "an authenticated connection stays";
    EXPECT_NE(line.find("Lambda-"), std::string::npos);
}

TEST(Access, TimeoutIsTenSecondsByDefaultAndOnlyWithAToken)
{
    EXPECT_EQ(server::ServerOptions{}.authTimeoutS, 10.0);
    auto o = fakeOptions();
    o.authTimeoutS = 0.05;
    TestServer s(o); // no token: nobody needs to authenticate
    RawConnection c(s.srv->port());
    EXPECT_FALSE(c.closedByPeer(500));
    c.write("*IDN?\n");
    std::string line;
    EXPECT_TRUE(c.read(line));
}

TEST(Access, ThreeWrongTokensCloseTheConnectionAndAreLoggedOnce)
{
    LoggingServer s(tokenOptions());
    RawConnection c(s.port());
    for (int i = 0; i < 2; ++i) {
        c.write("SYST:AUTH \"guess\";:SYST:ERR?\n");
        std::string line;
        ASSERT_TRUE(c.read(line));
        EXPECT_EQ(errorCode(line), -203) << line;
    }
    c.write("*IDN?\n");
    std::string line;
    ASSERT_TRUE(c.read(line)) << "two wrong tokens: still open";
    c.write("SYST:AUTH \"guess\"\n");
    EXPECT_TRUE(c.closedByPeer(5000)) << "the third wrong token closes the connection";

    RawConnection other(s.port());
    other.write(std::string("SYST:AUTH \"") + kToken + "\";:SYST:ERR?\n");
    ASSERT_TRUE(other.read(line));
    EXPECT_EQ(line, "0,\"No error\"") << "other connections are not affected";
    std::string log = s.stopAndRestore();
    EXPECT_EQ(count(log, "wrong token"), 1u) << log;
}

TEST(Access, RightTokenAfterTwoWrongOnesStillWorks)
{
    TestServer s(tokenOptions());
    auto c = s.connect();
    EXPECT_EQ(cmdCode(c, "SYST:AUTH \"s3cret\""), -203) << "a prefix is not the token";
    EXPECT_EQ(cmdCode(c, "SYST:AUTH \"s3cret-token-and-more\""), -203) << "nor is a longer one";
    cmd(c, std::string("SYST:AUTH \"") + kToken + "\"");
    cmd(c, "CONF:ADC:SAMP 256");
    EXPECT_EQ(q(c, "CONF:ADC:SAMP?"), "256");
}

namespace {

// Seconds for `reps` comparisons of `given` with `secret`.
double compareSeconds(const std::string &secret, const std::string &given, int reps)
{
    bool any = false;
    auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < reps; ++i)
        any = protocol::equalsConstantTime(secret, given) || any;
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_FALSE(any);
    return s;
}

double bestOf(int n, const std::function<double()> &run)
{
    double b = run();
    for (int i = 1; i < n; ++i)
        b = std::min(b, run());
    return b;
}

} // namespace

TEST(Access, TokenComparisonTakesTheSameTimeWhereverItDiffers)
{
    EXPECT_TRUE(protocol::equalsConstantTime("abc", "abc"));
    EXPECT_FALSE(protocol::equalsConstantTime("abc", "abd"));
    EXPECT_FALSE(protocol::equalsConstantTime("abc", "ab"));
    EXPECT_FALSE(protocol::equalsConstantTime("abc", "abcd"));
    EXPECT_FALSE(protocol::equalsConstantTime("abc", ""));
    EXPECT_FALSE(protocol::equalsConstantTime(std::string("a\0c", 3), "a"));
    // A long secret makes the time measurable: an early exit at the first differing byte
    // (operator==, memcmp) is thousands of times faster for `first` than for `last`.
    const std::string secret(256 * 1024, 'k');
    std::string first = secret, last = secret;
    first.front() = 'x';
    last.back() = 'x';
    const std::string shorter(16, 'k');
    const int reps = 20;
    double tFirst = bestOf(5, [&] { return compareSeconds(secret, first, reps); });
    double tLast = bestOf(5, [&] { return compareSeconds(secret, last, reps); });
    double tShort = bestOf(5, [&] { return compareSeconds(secret, shorter, reps); });
    EXPECT_GT(tFirst / tLast, 0.25) << "differs at the first byte: " << tFirst << " s, at the last: " << tLast << " s";
    EXPECT_GT(tShort / tLast, 0.25) << "a short guess: " << tShort << " s, a full-length one: " << tLast << " s";
}

TEST(Access, LockProtectsInitiateButNotPose)
{
    TestServer s;
    auto holder = s.connect();
    auto other = s.connect();
    EXPECT_EQ(q(holder, "SYST:LOCK:REQ?"), "1");
    EXPECT_EQ(cmdCode(other, "INIT:CONT ON"), -203);
    EXPECT_EQ(q(other, "INIT:CONT?"), "0") << "refused, changed nothing; the query still works";
    std::string error;
    EXPECT_FALSE(other.command("INIT:CONT ON", error));
    EXPECT_NE(error.find("lock"), std::string::npos) << error;
    cmd(other, "POSE 1,2,3,90");
    EXPECT_EQ(q(other, "POSE?"), "1,2,3,90") << "POSE stays open under the lock";
    cmd(holder, "INIT:CONT ON");
    EXPECT_EQ(q(other, "INIT:CONT?"), "1");
    EXPECT_GT(frame(other, "FETC:IF?").ifCodes.size(), 0u) << "fetches still work";
    EXPECT_EQ(frame(other, "MEAS:IF?").ifCodes.size(), 288u) << "measurements still work";
    cmd(holder, "SYST:LOCK:REL");
    cmd(other, "INIT:CONT OFF");
    EXPECT_EQ(q(other, "INIT:CONT?"), "0");
}

TEST(Access, ErrorsQuoteOnlyABoundedPartOfTheHeader)
{
    TestServer s(tokenOptions());
    RawConnection c(s.srv->port());
    std::string header = "CONF";
    while (header.size() < 60000)
        header += ":ABCDEFGH";
    c.write(header + "\n" + header + "?\nSYST:ERR?\nSYST:ERR?\n");
    for (int i = 0; i < 2; ++i) {
        std::string line;
        ASSERT_TRUE(c.read(line));
        EXPECT_EQ(errorCode(line), -113) << line.substr(0, 200);
        EXPECT_LE(line.size(), 300u) << "the message quotes a bounded prefix";
    }
}
