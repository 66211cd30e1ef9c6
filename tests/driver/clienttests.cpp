// The Qt client against a real in-process server (QSignalSpy inside gtest, QCoreApplication).
#include "fakeanswerserver.h"
#include "radarclient.h"
#include "testserver.h"

#include "derivedparams.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTcpServer>
#include <QTcpSocket>

#include <gtest/gtest.h>

#include <fstream>
#include <thread>

using namespace radar;
using namespace radar::test;
using radar::client::RadarClient;

namespace {

void ensureApp()
{
    static int argc = 1;
    static char name[] = "driver_client_tests";
    static char *argv[] = {name, nullptr};
    static QCoreApplication *app = new QCoreApplication(argc, argv);
    (void)app;
}

// Runs the event loop until `done` or the timeout.
bool waitFor(const std::function<bool()> &done, int timeoutMs = 5000)
{
    QElapsedTimer t;
    t.start();
    while (!done() && t.elapsed() < timeoutMs)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    return done();
}

bool waitConnected(RadarClient &c, int timeoutMs = 5000)
{
    return waitFor([&] { return c.state() == RadarClient::State::Connected; }, timeoutMs);
}

class ClientTest : public ::testing::Test {
protected:
    void SetUp() override { ensureApp(); }
};

} // namespace

TEST_F(ClientTest, ConnectsChecksIdentityAndReportsTheConfiguration)
{
    TestServer s;
    RadarClient c;
    QSignalSpy states(&c, &RadarClient::stateChanged);
    QSignalSpy configs(&c, &RadarClient::configReceived);
    c.connectToServer("127.0.0.1", s.srv->port());
    ASSERT_TRUE(waitConnected(c)) << c.stateReason().toStdString();
    EXPECT_TRUE(c.identity().contains("Lambda-FAKE"));
    ASSERT_GE(states.count(), 2);
    EXPECT_EQ(states.first().at(0).value<RadarClient::State>(), RadarClient::State::Connecting);
    ASSERT_TRUE(waitFor([&] { return configs.count() > 0; }));
    auto cfg = configs.first().at(0).value<RadarConfig>();
    EXPECT_EQ(cfg, RadarConfig{});
    EXPECT_EQ(configs.first().at(2).value<DerivedParams>().step, 80);
    c.disconnectFromServer();
    EXPECT_EQ(c.state(), RadarClient::State::Disconnected);
}

TEST_F(ClientTest, StreamingDeliversEveryFrameInOrder)
{
    TestServer s(fakeOptions(false));
    RadarClient c;
    std::vector<std::uint64_t> seqs;
    QObject::connect(&c, &RadarClient::framesArrived, [&](const std::vector<Frame> &frames) {
        for (const auto &f : frames) {
            EXPECT_EQ(f.kind, FrameKind::If);
            EXPECT_EQ(f.ifCodes.size(), 288u);
            seqs.push_back(f.seq);
        }
    });
    c.connectToServer("127.0.0.1", s.srv->port());
    ASSERT_TRUE(waitConnected(c));
    c.setStreaming(true);
    ASSERT_TRUE(waitFor([&] { return seqs.size() >= 100; }, 10000)) << seqs.size();
    for (std::size_t i = 1; i < seqs.size(); ++i)
        ASSERT_EQ(seqs[i], seqs[i - 1] + 1);
    EXPECT_EQ(c.framesMissed(), 0u);
    EXPECT_EQ(c.framesReceived(), seqs.size());
    c.setStreaming(false);
}

TEST_F(ClientTest, FallingBehindTheRingIsCountedAsGaps)
{
    auto o = fakeOptions(true);
    o.ringFrames = 1024;
    TestServer s(o);
    RadarClient c;
    std::vector<std::uint64_t> seqs;
    quint64 gapSum = 0;
    QObject::connect(&c, &RadarClient::framesArrived, [&](const std::vector<Frame> &frames) {
        for (const auto &f : frames)
            seqs.push_back(f.seq);
    });
    QObject::connect(&c, &RadarClient::gap, [&](quint64 n) { gapSum += n; });
    c.connectToServer("127.0.0.1", s.srv->port());
    ASSERT_TRUE(waitConnected(c));
    c.setStreaming(true);
    ASSERT_TRUE(waitFor([&] { return seqs.size() >= 10; }));
    // Stall the client's event loop while the unpaced server acquires more than its ring holds.
    auto sync = s.connect();
    std::uint64_t stallStart = seqs.back();
    Frame newest;
    std::string error;
    do {
        ASSERT_TRUE(sync.queryFrame("FETC:IF?", newest, error)) << error;
    } while (newest.seq < stallStart + 1500);
    ASSERT_TRUE(waitFor([&] { return gapSum > 0 && seqs.size() > 50; }, 10000))
        << "received " << seqs.size() << " gaps " << gapSum << " last " << (seqs.empty() ? 0 : seqs.back()) << " "
        << c.stateReason().toStdString();
    EXPECT_EQ(c.framesMissed(), gapSum);
    EXPECT_EQ(c.framesReceived() + c.framesMissed(), seqs.back() - seqs.front() + 1) << "every seq is either received or missed";
    for (std::size_t i = 1; i < seqs.size(); ++i)
        ASSERT_GT(seqs[i], seqs[i - 1]);
}

TEST_F(ClientTest, ApplyConfigAndErrorsAsSignals)
{
    TestServer s;
    RadarClient c;
    QSignalSpy configs(&c, &RadarClient::configReceived);
    QSignalSpy failures(&c, &RadarClient::commandFailed);
    c.connectToServer("127.0.0.1", s.srv->port());
    ASSERT_TRUE(waitConnected(c));
    ASSERT_TRUE(waitFor([&] { return configs.count() == 1; }));
    RadarConfig cfg;
    cfg.adc.divider = 2;
    cfg.adc.samples = 8000; // needs DIV first: 8000 * 8 would overflow the buffer
    cfg.processing.window = WindowKind::Hann;
    cfg.dds.pattern = SweepPattern::Triangle;
    cfg.dds.bandwidthHz = 150e6;
    cfg.detector.mode = DetectorMode::Threshold;
    cfg.detector.thresholdDb = -42;
    c.applyConfig(cfg);
    ASSERT_TRUE(waitFor([&] { return configs.count() == 2; }));
    EXPECT_EQ(failures.count(), 0) << (failures.count() ? failures.first().at(2).toString().toStdString() : "");
    EXPECT_EQ(configs.last().at(0).value<RadarConfig>(), cfg);
    EXPECT_GT(configs.last().at(1).toUInt(), configs.first().at(1).toUInt());
    auto sync = s.connect();
    std::string answer, error;
    ASSERT_TRUE(sync.query("CONF:ADC:SAMP?", answer, error));
    EXPECT_EQ(answer, "8000");

    c.sendCommand("CONF:ADC:SAMP 99999");
    ASSERT_TRUE(waitFor([&] { return failures.count() == 1; }));
    EXPECT_EQ(failures.first().at(0).toString(), "CONF:ADC:SAMP 99999");
    EXPECT_EQ(failures.first().at(1).toInt(), -222);
    EXPECT_TRUE(failures.first().at(2).toString().contains("16384")) << failures.first().at(2).toString().toStdString();

    bool called = false, ok = false;
    QByteArray got;
    c.query("CONF:ADC:DIV?", [&](bool o, const QByteArray &a, const QString &) {
        called = true;
        ok = o;
        got = a;
    });
    ASSERT_TRUE(waitFor([&] { return called; }));
    EXPECT_TRUE(ok);
    EXPECT_EQ(got, "2");
    called = false;
    QString why;
    c.query("NO:SUCH?", [&](bool o, const QByteArray &, const QString &e) {
        called = true;
        ok = o;
        why = e;
    });
    ASSERT_TRUE(waitFor([&] { return called; }));
    EXPECT_FALSE(ok);
    EXPECT_TRUE(why.startsWith("-113")) << why.toStdString();
    EXPECT_EQ(c.state(), RadarClient::State::Connected);
}

TEST_F(ClientTest, LockIsReportedAndRefusedWhileAnotherHoldsIt)
{
    TestServer s;
    RadarClient a, b;
    QSignalSpy lockA(&a, &RadarClient::lockChanged);
    QSignalSpy failB(&b, &RadarClient::commandFailed);
    a.connectToServer("127.0.0.1", s.srv->port());
    b.connectToServer("127.0.0.1", s.srv->port());
    ASSERT_TRUE(waitConnected(a) && waitConnected(b));
    a.requestLock();
    ASSERT_TRUE(waitFor([&] { return lockA.count() == 1; }));
    EXPECT_TRUE(lockA.first().at(0).toBool());
    b.requestLock();
    ASSERT_TRUE(waitFor([&] { return failB.count() == 1; }));
    EXPECT_EQ(failB.first().at(1).toInt(), -203);
    b.sendCommand("CONF:ADC:SAMP 256");
    ASSERT_TRUE(waitFor([&] { return failB.count() == 2; }));
    EXPECT_EQ(failB.last().at(1).toInt(), -203);
    a.releaseLock();
    EXPECT_FALSE(lockA.last().at(0).toBool());
}

TEST_F(ClientTest, RefusedThenReconnectsWhenTheServerAppears)
{
    uint16_t port;
    {
        TestServer probe; // find a free port, then free it
        port = probe.srv->port();
    }
    RadarClient c;
    c.setReconnectDelaysMs(50, 200);
    c.connectToServer("127.0.0.1", port);
    ASSERT_TRUE(waitFor([&] { return c.state() == RadarClient::State::Refused; }));
    EXPECT_FALSE(c.stateReason().isEmpty());
    auto o = fakeOptions();
    o.port = port;
    o.quiet = true;
    server::RadarServer srv(o);
    std::string error;
    ASSERT_TRUE(srv.start(error)) << error;
    EXPECT_TRUE(waitConnected(c, 5000)) << c.stateReason().toStdString();
    // Lost when it goes away, connected again when it is back.
    srv.stop();
    ASSERT_TRUE(waitFor([&] { return c.state() == RadarClient::State::Lost; }));
    server::RadarServer again(o);
    ASSERT_TRUE(again.start(error)) << error;
    EXPECT_TRUE(waitConnected(c, 5000)) << c.stateReason().toStdString();
}

TEST_F(ClientTest, UnknownServerIsRefusedAsIncompatible)
{
    QTcpServer fake;
    ASSERT_TRUE(fake.listen(QHostAddress::LocalHost));
    QObject::connect(&fake, &QTcpServer::newConnection, [&] {
        QTcpSocket *s = fake.nextPendingConnection();
        QObject::connect(s, &QTcpSocket::readyRead, s, [s] {
            s->readAll();
            s->write("ACME,Toaster,42,1.0\n0,\"No error\"\n");
        });
    });
    RadarClient c;
    c.connectToServer("127.0.0.1", fake.serverPort());
    ASSERT_TRUE(waitFor([&] { return c.state() == RadarClient::State::Incompatible; }));
    EXPECT_TRUE(c.stateReason().contains("not a Lambda radar server")) << c.stateReason().toStdString();
    QCoreApplication::processEvents(QEventLoop::AllEvents, 300);
    EXPECT_EQ(c.state(), RadarClient::State::Incompatible) << "no reconnect to an unknown server";
}

TEST_F(ClientTest, SilentServerTimesOut)
{
    QTcpServer silent;
    ASSERT_TRUE(silent.listen(QHostAddress::LocalHost));
    RadarClient c;
    c.setConnectTimeoutMs(300);
    c.setReconnectDelaysMs(5000, 5000);
    c.connectToServer("127.0.0.1", silent.serverPort());
    ASSERT_TRUE(waitFor([&] { return c.state() == RadarClient::State::Refused; }, 3000));
    EXPECT_TRUE(c.stateReason().contains("no answer")) << c.stateReason().toStdString();
}

TEST_F(ClientTest, WrongTokenIsAuthFailedRightTokenConnects)
{
    std::string path = std::string(RADAR_BINARY_DIR) + "/driver-client-token.txt";
    {
        std::ofstream(path) << "tok-123\n";
    }
    auto o = fakeOptions();
    o.tokenFile = path;
    TestServer s(o);
    RadarClient bad;
    bad.connectToServer("127.0.0.1", s.srv->port(), "nope");
    ASSERT_TRUE(waitFor([&] { return bad.state() == RadarClient::State::AuthFailed; }));
    RadarClient good;
    QSignalSpy configs(&good, &RadarClient::configReceived);
    good.connectToServer("127.0.0.1", s.srv->port(), "tok-123");
    ASSERT_TRUE(waitConnected(good));
    EXPECT_TRUE(waitFor([&] { return configs.count() == 1; })) << "authenticated queries work";
}

TEST_F(ClientTest, AServerThatWantsATokenIsSaidSoWhenNoneOrAWrongOneIsGiven)
{
    std::string path = std::string(RADAR_BINARY_DIR) + "/driver-client-token2.txt";
    {
        std::ofstream(path) << "tok-456\n";
    }
    auto o = fakeOptions();
    o.tokenFile = path;
    TestServer s(o);
    RadarClient none;
    QSignalSpy asked(&none, &RadarClient::tokenNeeded);
    none.connectToServer("127.0.0.1", s.srv->port());
    ASSERT_TRUE(waitFor([&] { return asked.count() == 1; })) << none.stateReason().toStdString();
    EXPECT_EQ(none.state(), RadarClient::State::AuthFailed);
    EXPECT_TRUE(asked.first().at(0).toString().contains("needs a token")) << asked.first().at(0).toString().toStdString();
    RadarClient wrong;
    QSignalSpy refused(&wrong, &RadarClient::tokenNeeded);
    wrong.connectToServer("127.0.0.1", s.srv->port(), "nope");
    ASSERT_TRUE(waitFor([&] { return refused.count() == 1; }));
    EXPECT_TRUE(refused.first().at(0).toString().contains("refused the token")) << refused.first().at(0).toString().toStdString();

    // Without a token on a server without one: no question, just connected.
    TestServer open;
    RadarClient plain;
    QSignalSpy notAsked(&plain, &RadarClient::tokenNeeded);
    plain.connectToServer("127.0.0.1", open.srv->port());
    ASSERT_TRUE(waitConnected(plain));
    EXPECT_EQ(notAsked.count(), 0);
}

TEST_F(ClientTest, StreamingResumesAfterTheServerRestarts)
{
    uint16_t port;
    auto o = fakeOptions(false);
    o.quiet = true;
    {
        TestServer probe;
        port = probe.srv->port();
    }
    o.port = port;
    auto first = std::make_unique<server::RadarServer>(o);
    std::string error;
    ASSERT_TRUE(first->start(error)) << error;
    RadarClient c;
    c.setReconnectDelaysMs(50, 200);
    std::vector<std::uint64_t> seqs;
    QObject::connect(&c, &RadarClient::framesArrived, [&](const std::vector<Frame> &frames) {
        for (const auto &f : frames)
            seqs.push_back(f.seq);
    });
    c.connectToServer("127.0.0.1", port);
    c.setStreaming(true);
    ASSERT_TRUE(waitFor([&] { return seqs.size() >= 30; }, 10000));
    first.reset(); // the server goes away; a new one counts seq from 1 again
    ASSERT_TRUE(waitFor([&] { return c.state() == RadarClient::State::Lost; }));
    std::size_t before = seqs.size();
    server::RadarServer second(o);
    ASSERT_TRUE(second.start(error)) << error;
    ASSERT_TRUE(waitFor([&] { return seqs.size() >= before + 30; }, 10000)) << "streaming resumed after the reconnect";
    EXPECT_LT(seqs[before], seqs[before - 1]) << "the new server's seqs";
    EXPECT_EQ(c.framesMissed(), 0u) << "a restart is not a gap";
    for (std::size_t i = before + 1; i < seqs.size(); ++i)
        ASSERT_EQ(seqs[i], seqs[i - 1] + 1);
}

namespace {

// A scripted server for the malformed-answer tests: a Lambda identity, errors for the
// configuration queries the client sends on connecting, and `frameReply` for MEAS:IF?.
FakeAnswerServer::Responder scripted(std::string frameReply, bool closeAfterFrame = false)
{
    return [=](const std::string &line) -> FakeAnswerServer::Reply {
        if (line.rfind("*IDN?", 0) == 0)
            return FakeAnswerServer::identity();
        if (line.rfind("*OPC?", 0) == 0)
            return {"1\n0,\"No error\"\n", false};
        if (line.rfind("SYST:LOCK?", 0) == 0)
            return {"0\n0,\"No error\"\n", false};
        if (line.rfind("MEAS:IF?", 0) == 0)
            return {frameReply, closeAfterFrame};
        if (line.rfind("SIM:SCEN?", 0) == 0)
            return {"#1 hall\n0,\"No error\"\n", false};
        if (line.rfind("CONF:", 0) == 0 && line.find('?') != std::string::npos)
            return {"-113,\"Undefined header\"\n", false};
        return FakeAnswerServer::noError();
    };
}

struct QueryOutcome {
    bool called = false, ok = false;
    QByteArray answer;
    QString error;
};

void ask(RadarClient &c, const QString &query, QueryOutcome &out)
{
    c.query(query, [&out](bool ok, const QByteArray &answer, const QString &error) {
        out.called = true;
        out.ok = ok;
        out.answer = answer;
        out.error = error;
    });
}

} // namespace

TEST_F(ClientTest, MalformedBlocksDropTheConnectionWithTheReasonAndReconnect)
{
    const std::vector<MalformedBlock> cases = malformedBlocks();
    for (const auto &k : cases) {
        FakeAnswerServer server(scripted(k.reply));
        RadarClient c;
        c.setReconnectDelaysMs(50, 50);
        QStringList reasons;
        QObject::connect(&c, &RadarClient::stateChanged, [&](RadarClient::State, const QString &why) { reasons << why; });
        c.connectToServer("127.0.0.1", server.port());
        ASSERT_TRUE(waitConnected(c)) << c.stateReason().toStdString();
        QueryOutcome o;
        ask(c, "MEAS:IF?", o);
        ASSERT_TRUE(waitFor([&] { return o.called; }, 3000)) << k.reply << ": the query never ended";
        EXPECT_FALSE(o.ok) << k.reply;
        const QString all = reasons.join(" | ");
        EXPECT_TRUE(all.contains(QString::fromStdString(k.says))) << k.reply << ": " << all.toStdString();
        EXPECT_TRUE(waitFor([&] { return server.connections() >= 2 && c.state() == RadarClient::State::Connected; }, 5000))
            << k.reply << ": reconnects, " << c.stateReason().toStdString();
    }
}

TEST_F(ClientTest, ABlockCutOffByTheServerClosingSaysSo)
{
    FakeAnswerServer server(scripted("#3100abc", true));
    RadarClient c;
    c.setReconnectDelaysMs(5000, 5000);
    c.connectToServer("127.0.0.1", server.port());
    ASSERT_TRUE(waitConnected(c));
    QueryOutcome o;
    ask(c, "MEAS:IF?", o);
    ASSERT_TRUE(waitFor([&] { return o.called && c.state() == RadarClient::State::Lost; }, 3000));
    EXPECT_FALSE(o.ok);
    EXPECT_TRUE(c.stateReason().contains("a block cut off after 3 of 100 bytes")) << c.stateReason().toStdString();
}

TEST_F(ClientTest, TextAnswersBeginningWithHashAreText)
{
    FakeAnswerServer server(scripted(""));
    RadarClient c;
    c.connectToServer("127.0.0.1", server.port());
    ASSERT_TRUE(waitConnected(c));
    QueryOutcome name, opc;
    ask(c, "SIM:SCEN?", name);
    ask(c, "*OPC?", opc);
    ASSERT_TRUE(waitFor([&] { return name.called && opc.called; }, 3000));
    EXPECT_TRUE(name.ok) << name.error.toStdString();
    EXPECT_EQ(name.answer, "#1 hall");
    EXPECT_TRUE(opc.ok) << opc.error.toStdString();
    EXPECT_EQ(opc.answer, "1") << "still in step";
    EXPECT_EQ(c.state(), RadarClient::State::Connected);
}
