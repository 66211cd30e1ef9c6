#pragma once
// A scripted "radar server" on a free loopback port for the clients' tests: it answers each
// line it receives with whatever bytes the test chooses - malformed blocks, text beginning with
// '#', answers cut off by closing - which a real server never sends.

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace radar::test {

class FakeAnswerServer {
public:
    struct Reply {
        std::string bytes;
        bool close = false; // close the connection after sending
    };
    using Responder = std::function<Reply(const std::string &line)>;

    explicit FakeAnswerServer(Responder responder);
    ~FakeAnswerServer();
    FakeAnswerServer(const FakeAnswerServer &) = delete;
    FakeAnswerServer &operator=(const FakeAnswerServer &) = delete;

    std::uint16_t port() const { return m_port; }
    std::string address() const { return "127.0.0.1:" + std::to_string(m_port); }
    int connections() const { return m_connections; }
    std::vector<std::string> lines() const;

    // The usual answers: *IDN? of a Lambda server, and 0,"No error" for a command.
    static Reply identity();
    static Reply noError();

private:
    void run();
    void serve(int fd);

    Responder m_responder;
    int m_listenFd = -1;
    std::uint16_t m_port = 0;
    std::atomic<bool> m_stop{false};
    std::atomic<int> m_connections{0};
    mutable std::mutex m_mutex;
    std::vector<std::string> m_lines;
    std::thread m_thread;
};

// Malformed block answers a broken server might send to a frame query, each followed by the
// SYST:ERR? line, with a phrase the client's error must contain. Both clients are tested on it.
struct MalformedBlock {
    std::string reply, says;
};
inline std::vector<MalformedBlock> malformedBlocks()
{
    const std::string ok = "0,\"No error\"\n";
    return {
        {"#9999999999\n" + ok, "block of 999999999 bytes"},
        {"#71000000" + ok, "no answer is larger than"},
        {"#0\n" + ok, "indefinite-length"},
        {"#-5\n" + ok, "malformed block header"},
        {"#3ab\n" + ok, "not a decimal number"},
        {"#15abcdefgh\n" + ok, "not followed by LF"},
    };
}

} // namespace radar::test
