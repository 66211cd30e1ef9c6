// The clients' answer reader on its own: lines, blocks, and every malformed block a broken or
// hostile server could send, fed whole and byte by byte.
#include "answerreader.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using radar::wire::AnswerKind;
using radar::wire::AnswerReader;
using radar::wire::answerKindOf;
using Result = AnswerReader::Result;

namespace {

// "#<d><len>": the header of a block of `length` bytes.
std::string blockHeader(std::size_t length)
{
    const std::string len = std::to_string(length);
    std::string header(1, '#');
    header += std::to_string(len.size());
    header += len;
    return header;
}

struct Taken {
    Result result;
    std::string answer;
};

// Feeds `bytes` one at a time and takes answers of the given kinds as they complete.
std::vector<Taken> feedBytewise(AnswerReader &r, const std::string &bytes, const std::vector<AnswerKind> &kinds)
{
    std::vector<Taken> out;
    for (char c : bytes) {
        r.append(&c, 1);
        while (out.size() < kinds.size()) {
            std::string answer;
            Result res = r.next(kinds[out.size()], answer);
            if (res == Result::Incomplete)
                break;
            out.push_back({res, answer});
            if (res == Result::Malformed)
                return out;
        }
    }
    return out;
}

Result readOne(const std::string &bytes, AnswerKind kind, std::string &answer, std::string &error)
{
    AnswerReader r;
    r.append(bytes.data(), bytes.size());
    Result res = r.next(kind, answer);
    error = r.error();
    return res;
}

} // namespace

TEST(AnswerReader, LinesAndBlocksByteByByte)
{
    AnswerReader r;
    const std::string block("he\nl\0o", 6);
    auto got = feedBytewise(r, "1\r\n#16" + block + "\n0,\"No error\"\n-230,\"stale\"\n",
                            {AnswerKind::Text, AnswerKind::Block, AnswerKind::Text, AnswerKind::Block});
    ASSERT_EQ(got.size(), 4u);
    EXPECT_EQ(got[0].result, Result::Text);
    EXPECT_EQ(got[0].answer, "1");
    EXPECT_EQ(got[1].result, Result::Block);
    EXPECT_EQ(got[1].answer, block) << "a block carries any bytes, LF and NUL included";
    EXPECT_EQ(got[2].answer, "0,\"No error\"");
    EXPECT_EQ(got[3].result, Result::Text) << "a failed frame query answers only its error line";
    EXPECT_EQ(got[3].answer, "-230,\"stale\"");
    EXPECT_EQ(r.buffered(), 0u);
    EXPECT_TRUE(r.cutOffDescription().empty());
}

TEST(AnswerReader, TextAnswersBeginningWithHashAreText)
{
    AnswerReader r;
    auto got = feedBytewise(r, "#1 hall\n#9999999999 name\n1\n", {AnswerKind::Text, AnswerKind::Text, AnswerKind::Text});
    ASSERT_EQ(got.size(), 3u);
    EXPECT_EQ(got[0].result, Result::Text);
    EXPECT_EQ(got[0].answer, "#1 hall");
    EXPECT_EQ(got[1].answer, "#9999999999 name");
    EXPECT_EQ(got[2].answer, "1");
}

TEST(AnswerReader, MalformedBlocksAreRefusedWithTheReason)
{
    struct Case {
        std::string bytes, says;
    };
    const std::vector<Case> cases{
        {"#9999999999\n", "block of 999999999 bytes"},
        {"#71000000", "no answer is larger than"},
        {"#0\n", "indefinite-length block (#0)"},
        {"#-5\n", "malformed block header \"#-\""},
        {"#3ab", "block length \"ab\" that is not a decimal number"},
        {"#3-12abc\n", "not a decimal number"},
        {"#15abcdefgh\n", "not followed by LF"},
    };
    for (const auto &c : cases) {
        std::string answer, error;
        EXPECT_EQ(readOne(c.bytes, AnswerKind::Block, answer, error), Result::Malformed) << c.bytes;
        EXPECT_NE(error.find(c.says), std::string::npos) << c.bytes << ": " << error;
        AnswerReader bytewise;
        auto got = feedBytewise(bytewise, c.bytes, {AnswerKind::Block});
        ASSERT_EQ(got.size(), 1u) << c.bytes << " byte by byte";
        EXPECT_EQ(got[0].result, Result::Malformed) << c.bytes << " byte by byte";
    }
}

TEST(AnswerReader, AfterAFaultNothingMoreIsReadUntilCleared)
{
    AnswerReader r;
    const std::string bytes = "#15abcdefgh\n0,\"No error\"\n";
    r.append(bytes.data(), bytes.size());
    std::string answer;
    ASSERT_EQ(r.next(AnswerKind::Block, answer), Result::Malformed);
    EXPECT_EQ(r.next(AnswerKind::Text, answer), Result::Malformed) << "the next answer is not read as if in step";
    r.append("1\n", 2);
    EXPECT_EQ(r.next(AnswerKind::Text, answer), Result::Malformed);
    EXPECT_EQ(r.buffered(), 0u) << "nothing kept after the fault";
    r.clear();
    r.append("1\n", 2);
    EXPECT_EQ(r.next(AnswerKind::Text, answer), Result::Text);
    EXPECT_EQ(answer, "1");
}

TEST(AnswerReader, TheLargestFrameIsReadAndOneByteMoreIsRefusedBeforeItArrives)
{
    const std::size_t largest = AnswerReader::kMaxBlockBytes;
    // 64-byte header plus 131073 float32 bins: a 16384-sample capture padded 16 times.
    EXPECT_GE(largest, 64u + 131073u * 4u);
    EXPECT_LT(largest, 1024u * 1024u);
    const std::string bytes = blockHeader(largest) + std::string(largest, 'x') + "\n";
    std::string answer, error;
    EXPECT_EQ(readOne(bytes, AnswerKind::Block, answer, error), Result::Block) << error;
    EXPECT_EQ(answer.size(), largest);

    AnswerReader r;
    const std::string tooBig = std::to_string(largest + 1);
    const std::string header = blockHeader(largest + 1);
    r.append(header.data(), header.size());
    EXPECT_EQ(r.next(AnswerKind::Block, answer), Result::Malformed) << "refused from the header alone";
    EXPECT_NE(r.error().find(tooBig), std::string::npos) << r.error();
}

TEST(AnswerReader, EndlessLinesAreRefused)
{
    AnswerReader r(1000, 100);
    std::string answer;
    const std::string line(100, 'a');
    r.append(line.data(), line.size());
    EXPECT_EQ(r.next(AnswerKind::Text, answer), Result::Incomplete);
    r.append("a", 1);
    EXPECT_EQ(r.next(AnswerKind::Text, answer), Result::Malformed);
    EXPECT_NE(r.error().find("longer than 100 bytes without LF"), std::string::npos) << r.error();
}

TEST(AnswerReader, SaysWhatAClosedConnectionCutOff)
{
    AnswerReader r;
    std::string answer;
    r.append("#3100abc", 8);
    EXPECT_EQ(r.next(AnswerKind::Block, answer), Result::Incomplete);
    EXPECT_EQ(r.cutOffDescription(), "a block cut off after 3 of 100 bytes");
    r.clear();
    r.append("0,\"No", 5);
    EXPECT_EQ(r.next(AnswerKind::Text, answer), Result::Incomplete);
    EXPECT_EQ(r.cutOffDescription(), "an answer line cut off after 5 bytes");
}

TEST(AnswerReader, FrameQueriesAnswerBlocksEverythingElseText)
{
    for (const char *q : {"FETC:IF?", "FETC:IF? 12", "fetch:spectrum? 3;:SYST:ERR?", ":MEAS:IF?", "  MEASure:SPEC?", "meas:spectrum?"})
        EXPECT_EQ(answerKindOf(q), AnswerKind::Block) << q;
    for (const char *q : {"SIM:SCEN?", "CONF:ALL?", "MEAS:TARG?", "FETC:TARG?", "*IDN?", "SYST:ERR?", "FETC:IF", "MEAS:SPECT?",
                          "FETCHX:IF?", "MEAS:IF:X?", ""})
        EXPECT_EQ(answerKindOf(q), AnswerKind::Text) << q;
}
