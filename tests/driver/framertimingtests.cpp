// Framing and parsing take time linear in the input (issue 11: blanks before a 4 MB SIM:SCEN
// block cost O(n^2) and froze the network thread). Each check feeds a small and a large input
// of the same shape, each repeated so that both runs process the same number of bytes, and
// compares their cost per byte measured in the same run (best of several repetitions). Linear
// code gives a ratio near 1 (cache effects make it up to ~2); quadratic code gives the size
// ratio (8) or more. No wall-clock threshold.
#include "commandtable.h"
#include "messageframer.h"
#include "scpiparser.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <iostream>
#include <string>

using namespace radar::protocol;

namespace {

constexpr int kRepetitions = 5;
constexpr double kMaxRatio = 4.0;

std::string block(std::size_t bytes)
{
    std::string len = std::to_string(bytes);
    std::string out(1, '#');
    out.push_back(static_cast<char>('0' + len.size()));
    out.append(len);
    out.append(bytes, 'x');
    return out;
}

// Seconds to frame `input` `times` times with fresh framers, fed in pieces of `chunk` bytes.
// The framed messages are checked, so that a framer that drops its work fails too.
double frameSeconds(const std::string &input, std::size_t chunk, int times, std::size_t maxMessage, std::size_t maxScene,
                    bool expectOverrun)
{
    auto start = std::chrono::steady_clock::now();
    for (int t = 0; t < times; ++t) {
        MessageFramer f(maxMessage, maxScene);
        std::string_view rest = input;
        int messages = 0;
        while (!rest.empty()) {
            std::size_t used = 0;
            FramedMessage m;
            bool got = f.next(rest.substr(0, std::min(chunk, rest.size())), used, m);
            rest.remove_prefix(used);
            if (got) {
                ++messages;
                EXPECT_EQ(m.overrun, expectOverrun);
                EXPECT_EQ(m.overrun ? 0u : input.size() - 1, m.text.size());
            }
        }
        EXPECT_EQ(messages, 1);
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double best(const std::function<double()> &run)
{
    double b = run();
    for (int i = 1; i < kRepetitions; ++i)
        b = std::min(b, run());
    return b;
}

struct Shape {
    const char *name;
    std::function<std::string(std::size_t)> make; // a message of about n bytes, LF included
    std::size_t maxMessage;
    std::size_t maxScene;
    bool overrun;
};

// Per-byte cost of the large input over that of the small one.
double costRatio(const Shape &s, std::size_t small, std::size_t large, std::size_t chunk)
{
    std::string a = s.make(small);
    std::string b = s.make(large);
    int times = static_cast<int>(b.size() / a.size());
    double ta = best([&] { return frameSeconds(a, chunk, times, s.maxMessage, s.maxScene, s.overrun); });
    double tb = best([&] { return frameSeconds(b, chunk, 1, s.maxMessage, s.maxScene, s.overrun); });
    return (tb / double(b.size())) / (ta / (double(a.size()) * times));
}

const std::size_t kSmall = 512 * 1024;
const std::size_t kLarge = 4 * 1024 * 1024 - 64 * 1024;

std::vector<Shape> shapes()
{
    const std::size_t big = 8 * 1024 * 1024;
    return {
        // Blanks before the header, then the scene block: the limit is the real 4 MiB.
        {"blanks then scene block", [](std::size_t n) {
             std::string s(n / 512, ' ');
             s += "SIM:SCEN ";
             return s + block(n - s.size() - 16) + "\n";
         }, MessageFramer::kMaxMessage, MessageFramer::kMaxSceneMessage, false},
        // Block data in a message that is not a scene (limits raised so that size can grow).
        {"block in another message", [](std::size_t n) { return "X " + block(n - 16) + "\n"; }, big, big, false},
        {"long quoted string", [](std::size_t n) { return "POSE \"" + std::string(n - 8, 'q') + "\"\n"; }, big, big, false},
        {"blanks only", [](std::size_t n) { return std::string(n - 1, ' ') + "\n"; }, big, big, false},
        // Too long for the default limits: discarded, but still read to its LF.
        {"overlong discarded", [](std::size_t n) { return "POSE " + std::string(n - 6, '1') + "\n"; },
         MessageFramer::kMaxMessage, MessageFramer::kMaxSceneMessage, true},
    };
}

} // namespace

TEST(FramerTiming, LinearInChunks)
{
    for (const Shape &s : shapes()) {
        double r = costRatio(s, kSmall, kLarge, 64 * 1024);
        std::cout << "[ ratio    ] " << s.name << ", 64 KiB chunks: " << r << "\n";
        EXPECT_LT(r, kMaxRatio) << s.name << ": per-byte cost of 4 MiB is " << r << " times that of 512 KiB";
    }
}

TEST(FramerTiming, LinearByteByByte)
{
    for (const Shape &s : shapes()) {
        double r = costRatio(s, kSmall, kLarge, 1);
        std::cout << "[ ratio    ] " << s.name << ", byte by byte: " << r << "\n";
        EXPECT_LT(r, kMaxRatio) << s.name << ": per-byte cost of 4 MiB is " << r << " times that of 512 KiB";
    }
}

namespace {

// Seconds to parse `message` `times` times and resolve every unit against a small table.
double parseSeconds(const std::string &message, int times)
{
    CommandTable table;
    table.add(1, "CONFigure:DDS:BWIDth", true, true);
    table.add(2, "SYSTem:ERRor[:NEXT]", true, false);
    table.add(3, "*CLS", false, true);
    table.add(4, "POSE", true, true);
    auto start = std::chrono::steady_clock::now();
    std::size_t resolved = 0;
    for (int t = 0; t < times; ++t) {
        std::vector<std::string> path;
        for (const ProgramUnit &u : parseMessage(message))
            resolved += table.resolve(u, path).id >= 0;
    }
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_GE(resolved, 0u);
    return s;
}

double parseRatio(const std::function<std::string(std::size_t)> &make)
{
    std::string a = make(8 * 1024);
    std::string b = make(64 * 1024);
    int times = static_cast<int>(b.size() / a.size());
    double ta = best([&] { return parseSeconds(a, times * 8); });
    double tb = best([&] { return parseSeconds(b, 8); });
    return (tb / (double(b.size()) * 8)) / (ta / (double(a.size()) * times * 8));
}

std::string repeatTo(std::size_t n, const std::string &first, const std::string &unit)
{
    std::string s = first;
    while (s.size() + unit.size() <= n)
        s += unit;
    return s;
}

} // namespace

TEST(ParserTiming, LinearOnMessagesUpTo64KiB)
{
    struct Case {
        const char *name;
        std::function<std::string(std::size_t)> make;
    } cases[] = {
        {"many units", [](std::size_t n) { return repeatTo(n, "*CLS", ";*CLS"); }},
        {"many compound units", [](std::size_t n) { return repeatTo(n, "CONF:DDS:BWID 1", ";BWID 2"); }},
        {"long header", [](std::size_t n) { return repeatTo(n, "A", ":A"); }},
        {"many parameters", [](std::size_t n) { return repeatTo(n, "POSE 1", ",1"); }},
        {"many strings", [](std::size_t n) { return repeatTo(n, "POSE 'a'", ",'a''b'"); }},
        {"many blocks", [](std::size_t n) { return repeatTo(n, "POSE #11a", ",#11;"); }},
        {"many bad units", [](std::size_t n) { return repeatTo(n, "X?", ";X?"); }},
    };
    for (const Case &c : cases) {
        double r = parseRatio(c.make);
        std::cout << "[ ratio    ] " << c.name << ": " << r << "\n";
        EXPECT_LT(r, kMaxRatio) << c.name << ": per-byte cost of 64 KiB is " << r << " times that of 8 KiB";
    }
}
