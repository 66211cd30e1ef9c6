// The sync client against a scripted server that sends malformed answers: every one is a failed
// call naming the fault, the connection is dropped (never read out of step), and nothing huge
// is allocated for a block length the server made up.
#include "fakeanswerserver.h"
#include "syncclient.h"

#include <gtest/gtest.h>

#include <string>

using radar::client::SyncClient;
using radar::test::FakeAnswerServer;
using radar::test::MalformedBlock;
using radar::test::malformedBlocks;

namespace {

// A server that answers *IDN?, *OPC? and commands as a real one, and `frameQuery` (MEAS:IF?)
// and `textQuery` (SIM:SCEN?) with the given bytes.
FakeAnswerServer::Responder scripted(std::string frameReply, std::string textReply, bool closeAfterFrame = false)
{
    return [=](const std::string &line) -> FakeAnswerServer::Reply {
        if (line.rfind("*IDN?", 0) == 0)
            return FakeAnswerServer::identity();
        if (line.rfind("*OPC?", 0) == 0)
            return {"1\n0,\"No error\"\n", false};
        if (line.rfind("MEAS:IF?", 0) == 0)
            return {frameReply, closeAfterFrame};
        if (line.rfind("SIM:SCEN?", 0) == 0)
            return {textReply, false};
        return FakeAnswerServer::noError();
    };
}

struct Outcome {
    bool ok = false;
    std::string answer, error;
    bool connectedAfter = false;
};

Outcome askFrame(const std::string &reply, bool close = false)
{
    FakeAnswerServer server(scripted(reply, "x\n0,\"No error\"\n", close));
    SyncClient c;
    Outcome o;
    EXPECT_TRUE(c.connect(server.address(), 5000, o.error)) << o.error;
    o.ok = c.query("MEAS:IF?", o.answer, o.error);
    o.connectedAfter = c.isConnected();
    return o;
}

} // namespace

TEST(SyncClientAnswers, MalformedBlocksFailTheCallAndDropTheConnection)
{
    const std::vector<MalformedBlock> cases = malformedBlocks();
    for (const auto &c : cases) {
        Outcome o = askFrame(c.reply);
        EXPECT_FALSE(o.ok) << c.reply;
        EXPECT_NE(o.error.find(c.says), std::string::npos) << c.reply << ": " << o.error;
        EXPECT_FALSE(o.connectedAfter) << c.reply << ": the stream is out of step, so the connection is closed";
    }
}

TEST(SyncClientAnswers, ABlockCutOffByTheServerClosingSaysSo)
{
    Outcome o = askFrame("#3100abc", true);
    EXPECT_FALSE(o.ok);
    EXPECT_NE(o.error.find("a block cut off after 3 of 100 bytes"), std::string::npos) << o.error;
}

TEST(SyncClientAnswers, AGoodBlockStillWorks)
{
    Outcome o = askFrame("#15hello\n0,\"No error\"\n");
    EXPECT_TRUE(o.ok) << o.error;
    EXPECT_EQ(o.answer, "hello");
    EXPECT_TRUE(o.connectedAfter);
}

TEST(SyncClientAnswers, TextAnswersBeginningWithHashAreText)
{
    FakeAnswerServer server(scripted("", "#1 hall\n0,\"No error\"\n"));
    SyncClient c;
    std::string answer, error;
    ASSERT_TRUE(c.connect(server.address(), 5000, error)) << error;
    ASSERT_TRUE(c.query("SIM:SCEN?", answer, error)) << error;
    EXPECT_EQ(answer, "#1 hall");
    ASSERT_TRUE(c.query("*OPC?", answer, error)) << error;
    EXPECT_EQ(answer, "1") << "still in step";
}

TEST(SyncClientAnswers, AnEndlessTextLineIsRefused)
{
    FakeAnswerServer server(scripted("", std::string(2 * 1024 * 1024, 'x')));
    SyncClient c;
    std::string answer, error;
    ASSERT_TRUE(c.connect(server.address(), 5000, error)) << error;
    EXPECT_FALSE(c.query("SIM:SCEN?", answer, error));
    EXPECT_NE(error.find("without LF"), std::string::npos) << error;
    EXPECT_FALSE(c.isConnected());
}
