// Unit tests of the SCPI protocol library: framing, parsing, header resolution, parameters and
// the error queue.
#include "commandtable.h"
#include "errorqueue.h"
#include "messageframer.h"
#include "parameters.h"
#include "scpiparser.h"

#include <gtest/gtest.h>

#include <string>

using namespace radar::protocol;

namespace {

std::vector<FramedMessage> frameAll(MessageFramer &f, const std::string &data)
{
    std::vector<FramedMessage> out;
    std::string_view rest = data;
    while (!rest.empty()) {
        std::size_t used = 0;
        FramedMessage m;
        bool got = f.next(rest, used, m);
        rest.remove_prefix(used);
        if (got)
            out.push_back(m);
    }
    return out;
}

std::string block(const std::string &bytes)
{
    std::string len = std::to_string(bytes.size());
    std::string out = "#";
    out += static_cast<char>('0' + len.size());
    out += len;
    out += bytes;
    return out;
}

} // namespace

TEST(MessageFramer, SplitsLinesAndStripsCr)
{
    MessageFramer f;
    auto m = frameAll(f, "*IDN?\r\nCONF:ALL?\n");
    ASSERT_EQ(m.size(), 2u);
    EXPECT_EQ(m[0].text, "*IDN?");
    EXPECT_EQ(m[1].text, "CONF:ALL?");
}

TEST(MessageFramer, KeepsPartialMessageAcrossCalls)
{
    MessageFramer f;
    EXPECT_TRUE(frameAll(f, "*ID").empty());
    auto m = frameAll(f, "N?\n");
    ASSERT_EQ(m.size(), 1u);
    EXPECT_EQ(m[0].text, "*IDN?");
}

TEST(MessageFramer, BlockMayContainLineFeeds)
{
    MessageFramer f;
    std::string payload = "{\n\"name\": \"x\"\n}";
    auto m = frameAll(f, "SIM:SCEN " + block(payload) + "\n*IDN?\n");
    ASSERT_EQ(m.size(), 2u);
    EXPECT_EQ(m[0].text, "SIM:SCEN " + block(payload));
    EXPECT_EQ(m[1].text, "*IDN?");
}

TEST(MessageFramer, OverlongMessageIsDiscardedAndNextOneWorks)
{
    MessageFramer f;
    std::string big(MessageFramer::kMaxMessage + 10, 'A');
    auto m = frameAll(f, "POSE " + big + "\n*IDN?\n");
    ASSERT_EQ(m.size(), 2u);
    EXPECT_TRUE(m[0].overrun);
    EXPECT_TRUE(m[0].text.empty());
    EXPECT_FALSE(m[1].overrun);
    EXPECT_EQ(m[1].text, "*IDN?");
}

TEST(MessageFramer, ExactLimitIsAccepted)
{
    MessageFramer f;
    std::string line(MessageFramer::kMaxMessage, 'B');
    auto m = frameAll(f, line + "\n");
    ASSERT_EQ(m.size(), 1u);
    EXPECT_FALSE(m[0].overrun);
    EXPECT_EQ(m[0].text.size(), MessageFramer::kMaxMessage);
}

TEST(MessageFramer, SceneMessageMayBeLargerUpToItsOwnLimit)
{
    MessageFramer f(1000, 5000);
    std::string payload(3000, 'x');
    auto m = frameAll(f, ":SIMulation:SCENe " + block(payload) + "\n");
    ASSERT_EQ(m.size(), 1u);
    EXPECT_FALSE(m[0].overrun);
    auto m2 = frameAll(f, "SIM:SCEN " + block(std::string(6000, 'y')) + "\n*CLS\n");
    ASSERT_EQ(m2.size(), 2u);
    EXPECT_TRUE(m2[0].overrun);
    EXPECT_EQ(m2[1].text, "*CLS");
    auto m3 = frameAll(f, "SYST:ERR? " + block(payload) + "\n");
    ASSERT_EQ(m3.size(), 1u);
    EXPECT_TRUE(m3[0].overrun) << "only SIMulation:SCENe gets the larger limit";
}

TEST(MessageFramer, GarbageBlockLengthCannotSwallowLaterCommandsOnceOverrun)
{
    MessageFramer f(100, 100);
    auto m = frameAll(f, "X #9999999999\n*IDN?\n");
    ASSERT_EQ(m.size(), 2u);
    EXPECT_TRUE(m[0].overrun);
    EXPECT_EQ(m[1].text, "*IDN?");
}

TEST(Parser, SplitsUnitsOutsideStringsAndBlocks)
{
    auto units = splitUnits("A \"x;y\";B #13a;b;C 'q;'");
    ASSERT_EQ(units.size(), 3u);
    EXPECT_EQ(units[0], "A \"x;y\"");
    EXPECT_EQ(units[1], "B #13a;b");
    EXPECT_EQ(units[2], "C 'q;'");
}

TEST(Parser, HeaderForms)
{
    auto u = parseUnit("  :CONF:DDS:BWID 250e6 ");
    EXPECT_FALSE(u.error.failed());
    EXPECT_TRUE(u.rooted);
    EXPECT_FALSE(u.query);
    ASSERT_EQ(u.nodes.size(), 3u);
    EXPECT_EQ(u.nodes[2], "BWID");
    ASSERT_EQ(u.params.size(), 1u);
    EXPECT_EQ(u.params[0].text, "250e6");

    auto c = parseUnit("*idn?");
    EXPECT_TRUE(c.common);
    EXPECT_TRUE(c.query);
    ASSERT_EQ(c.nodes.size(), 1u);
    EXPECT_EQ(c.nodes[0], "idn");
}

TEST(Parser, ParameterKinds)
{
    auto u = parseUnit("POSE 1.5 , -2,'it''s' , \"a\"\"b\",#15hello");
    ASSERT_FALSE(u.error.failed()) << u.error.message();
    ASSERT_EQ(u.params.size(), 5u);
    EXPECT_EQ(u.params[0].type, Parameter::Type::Token);
    EXPECT_EQ(u.params[1].text, "-2");
    EXPECT_EQ(u.params[2].type, Parameter::Type::String);
    EXPECT_EQ(u.params[2].text, "it's");
    EXPECT_EQ(u.params[3].text, "a\"b");
    EXPECT_EQ(u.params[4].type, Parameter::Type::Block);
    EXPECT_EQ(u.params[4].text, "hello");
}

TEST(Parser, BlockWithBinaryBytes)
{
    std::string bytes("a\0;\n\"b", 6);
    auto units = parseMessage("SIM:SCEN " + block(bytes) + ";*IDN?");
    ASSERT_EQ(units.size(), 2u);
    ASSERT_EQ(units[0].params.size(), 1u);
    EXPECT_EQ(units[0].params[0].text, bytes);
    EXPECT_TRUE(units[1].common);
}

struct SyntaxCase {
    const char *text;
    int code;
};

class ParserErrors : public ::testing::TestWithParam<SyntaxCase> {};

TEST_P(ParserErrors, ReportsCode)
{
    auto u = parseUnit(GetParam().text);
    EXPECT_EQ(u.error.code, GetParam().code) << GetParam().text << " -> " << u.error.message();
    EXPECT_FALSE(u.error.detail.empty());
}

INSTANTIATE_TEST_SUITE_P(All, ParserErrors,
                         ::testing::Values(SyntaxCase{"", -102}, SyntaxCase{"CONF:", -102}, SyntaxCase{"CONF::ALL?", -102},
                                           SyntaxCase{"1ABC", -102}, SyntaxCase{"CONF:ALL?x", -102}, SyntaxCase{"POSE 1,,2", -102},
                                           SyntaxCase{"POSE 1 2", -102}, SyntaxCase{"POSE \"abc", -102}, SyntaxCase{"SIM:SCEN #0abc", -102},
                                           SyntaxCase{"SIM:SCEN #15ab", -102}, SyntaxCase{"SIM:SCEN #x", -102},
                                           SyntaxCase{"CONF\x01:ALL?", -101}, SyntaxCase{"POSE \xff", -101},
                                           SyntaxCase{"POSE \"a\x02\"", -101}, SyntaxCase{"*", -102},
                                           SyntaxCase{"ABCDEFGHIJKLMNOPQRSTUVWXYZABCDEFGHIJ", -102}));

TEST(Parser, WhitespaceOnlyMessageIsEmpty)
{
    EXPECT_TRUE(parseMessage("   \t").empty());
    auto units = parseMessage("*IDN?;;*CLS");
    ASSERT_EQ(units.size(), 3u);
    EXPECT_EQ(units[1].error.code, -102);
    EXPECT_FALSE(units[2].error.failed()) << "one bad unit does not hide the next";
}

TEST(CommandTable, ShortLongOptionalAndCompoundHeaders)
{
    CommandTable t;
    t.add(1, "CONFigure:DDS:BWIDth", true, true);
    t.add(2, "CONFigure:DDS:NINCr", true, true);
    t.add(3, "SYSTem:ERRor[:NEXT]", true, false);
    t.add(4, "*IDN", true, false);
    t.add(5, "CONFigure:ADC:DIVider", true, true);
    std::vector<std::string> path;
    EXPECT_EQ(t.resolve(parseUnit("configure:dds:bwidth 1"), path).id, 1);
    EXPECT_EQ(t.resolve(parseUnit("NINC 5"), path).id, 2) << "compound header below CONF:DDS";
    EXPECT_EQ(t.resolve(parseUnit("*IDN?"), path).id, 4);
    EXPECT_EQ(t.resolve(parseUnit("NINCR?"), path).id, 2) << "common commands keep the path";
    EXPECT_EQ(t.resolve(parseUnit("CONF:ADC:DIV 2"), path).id, 5) << "falls back to the root";
    EXPECT_EQ(t.resolve(parseUnit(":SYST:ERR?"), path).id, 3);
    EXPECT_EQ(t.resolve(parseUnit("SYSTEM:ERROR:NEXT?"), path).id, 3);
    auto bad = t.resolve(parseUnit("CONF:DDS:BWI 1"), path);
    EXPECT_EQ(bad.id, -1);
    EXPECT_EQ(bad.error.code, -113);
    auto cmdOnly = t.resolve(parseUnit("SYST:ERR"), path);
    EXPECT_EQ(cmdOnly.error.code, -113);
    EXPECT_NE(cmdOnly.error.detail.find("query only"), std::string::npos);
    auto qOnly = t.resolve(parseUnit("*IDN"), path);
    EXPECT_EQ(qOnly.error.code, -113);
}

TEST(Parameters, DecimalForms)
{
    EXPECT_DOUBLE_EQ(*parseDecimal("250e6"), 250e6);
    EXPECT_DOUBLE_EQ(*parseDecimal("250000000"), 250e6);
    EXPECT_DOUBLE_EQ(*parseDecimal("+.5"), 0.5);
    EXPECT_DOUBLE_EQ(*parseDecimal("-3.E-2"), -0.03);
    for (const char *bad : {"", "e5", "1e", "0x10", "inf", "nan", "1.2.3", "1e999", "12a", "--1"})
        EXPECT_FALSE(parseDecimal(bad).has_value()) << bad;
}

TEST(Parameters, MinMaxDefAndRange)
{
    NumericLimits lim{1, 4095, 512};
    long long v = 0;
    EXPECT_FALSE(readInteger({Parameter::Type::Token, "MIN"}, "N", lim, v).failed());
    EXPECT_EQ(v, 1);
    EXPECT_FALSE(readInteger({Parameter::Type::Token, "maximum"}, "N", lim, v).failed());
    EXPECT_EQ(v, 4095);
    EXPECT_FALSE(readInteger({Parameter::Type::Token, "DEF"}, "N", lim, v).failed());
    EXPECT_EQ(v, 512);
    EXPECT_EQ(readInteger({Parameter::Type::Token, "4096"}, "N", lim, v).code, -222);
    EXPECT_EQ(readInteger({Parameter::Type::Token, "12.5"}, "N", lim, v).code, -222);
    EXPECT_EQ(readInteger({Parameter::Type::Token, "abc"}, "N", lim, v).code, -104);
    EXPECT_EQ(readInteger({Parameter::Type::String, "12"}, "N", lim, v).code, -104);
    EXPECT_EQ(v, 512) << "a failed read leaves the value alone";
}

TEST(Parameters, BooleanChoiceAndCount)
{
    bool b = false;
    EXPECT_FALSE(readBoolean({Parameter::Type::Token, "on"}, "X", b).failed());
    EXPECT_TRUE(b);
    EXPECT_FALSE(readBoolean({Parameter::Type::Token, "0"}, "X", b).failed());
    EXPECT_FALSE(b);
    EXPECT_EQ(readBoolean({Parameter::Type::Token, "yes"}, "X", b).code, -224);
    int i = -1;
    EXPECT_FALSE(readChoice({Parameter::Type::Token, "tri"}, "P", {"SAW", "TRIangle"}, i).failed());
    EXPECT_EQ(i, 1);
    auto e = readChoice({Parameter::Type::Token, "SINE"}, "P", {"SAW", "TRIangle"}, i);
    EXPECT_EQ(e.code, -224);
    EXPECT_NE(e.detail.find("SAW or TRIangle"), std::string::npos);
    ProgramUnit u = parseUnit("POSE 1,2");
    EXPECT_EQ(expectCount(u, 4).code, -109);
    EXPECT_EQ(expectCount(u, 1).code, -108);
    EXPECT_EQ(expectCount(parseUnit("*RST 1"), 0).code, -108);
    EXPECT_FALSE(expectCount(u, 2).failed());
}

TEST(ErrorQueue, OrderOverflowAndFormat)
{
    ErrorQueue q;
    EXPECT_EQ(q.popLine(), "0,\"No error\"");
    q.push(-222, "Data out of range; says \"why\"");
    EXPECT_EQ(q.count(), 1u);
    EXPECT_EQ(q.popLine(), "-222,\"Data out of range; says \"\"why\"\"\"");
    for (int i = 0; i < 40; ++i)
        q.push(-100 - i, std::string(1, 'e').append(std::to_string(i)));
    EXPECT_EQ(q.count(), ErrorQueue::kCapacity);
    EXPECT_EQ(q.popLine(), "-100,\"e0\"") << "oldest first";
    for (std::size_t i = 1; i + 1 < ErrorQueue::kCapacity; ++i)
        q.popLine();
    EXPECT_EQ(q.popLine(), "-350,\"Queue overflow\"");
    EXPECT_EQ(q.popLine(), "0,\"No error\"");
}

TEST(ScpiError, StandardMessagesForEveryCodeUsed)
{
    for (int c : {-100, -101, -102, -104, -108, -109, -113, -200, -203, -221, -222, -224, -230, -241, -350, -363})
        EXPECT_NE(standardMessage(c), "Error") << c;
    EXPECT_EQ(standardMessage(-363), "Input buffer overrun");
    EXPECT_EQ(ScpiError({-222, "x"}).message(), "Data out of range; x");
    EXPECT_EQ(formatErrorLine(-101, "a\x01z"), "-101,\"a?z\"");
}

TEST(ErrorQueue, MessagesAreCutSoTheQueueIsBoundedInBytes)
{
    ErrorQueue q;
    for (int i = 0; i < 40; ++i)
        q.push(-113, "Undefined header; unknown header " + std::string(64 * 1024, 'H'));
    EXPECT_EQ(q.count(), ErrorQueue::kCapacity);
    EXPECT_LE(q.messageBytes(), ErrorQueue::kCapacity * ErrorQueue::kMaxMessageBytes);
    std::string line = q.popLine();
    EXPECT_EQ(line.rfind("-113,\"Undefined header; unknown header HHH", 0), 0u) << line;
    EXPECT_EQ(line.size(), ErrorQueue::kMaxMessageBytes + 7) << "code, comma, quotes around 255 bytes";
    EXPECT_EQ(line.substr(line.size() - 4), "...\"");
    q.push(-222, "short");
    while (q.count() > 1)
        q.popLine();
    EXPECT_EQ(q.popLine(), "-222,\"short\"") << "short messages are kept whole";
}

TEST(ErrorQueue, MessagesQuoteABoundedPrefixOfTheInput)
{
    std::string huge(60000, '9');
    NumericLimits lim{1, 10, 1};
    double v = 0;
    ScpiError e = readNumber({Parameter::Type::Token, huge}, "N", lim, v);
    EXPECT_NE(e.code, 0);
    EXPECT_LT(e.detail.size(), 200u) << e.detail.substr(0, 300);
    int index = 0;
    e = readChoice({Parameter::Type::Token, std::string(60000, 'Z')}, "P", {"SAW"}, index);
    EXPECT_LT(e.detail.size(), 200u);
    std::string header = "A";
    while (header.size() < 60000)
        header += ":A";
    std::vector<std::string> path;
    CommandTable t;
    auto m = t.resolve(parseUnit(header), path);
    EXPECT_EQ(m.error.code, -113);
    EXPECT_LT(m.error.detail.size(), 200u);
    EXPECT_EQ(excerpt("abcdef", 5), "ab...");
    EXPECT_EQ(excerpt("abcde", 5), "abcde");
}
