// lambda-radard delivery rate: frames per second delivered to one client over loopback by
// pipelined FETCh:IF? <after_seq> of 288-sample IF frames, the sim backend acquiring as fast as
// it goes (--fast). Baseline, measured in the same run: a bare loopback server answering the same
// pipelined request lines with a 640-byte block from memory. Goal: >= 5000 frames/s, no gap.

#include "radarserver.h"

#include <benchmark/benchmark.h>

#include <arpa/inet.h>
#include <atomic>
#include <chrono>
#include <cstring>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <string>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>

namespace {

constexpr int kDepth = 16;            // fetches in flight
constexpr std::size_t kFrameBytes = 64 + 288 * 2;

int connectLoopback(uint16_t port)
{
    int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd, reinterpret_cast<sockaddr *>(&a), sizeof a) != 0) {
        ::close(fd);
        return -1;
    }
    int one = 1;
    setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    return fd;
}

// Reads definite-length block responses from a socket.
class BlockReader {
public:
    explicit BlockReader(int fd) : m_fd(fd) {}
    // The next block's payload start and size (valid until the next call); false on error.
    bool next(const char *&data, std::size_t &size)
    {
        while (true) {
            if (m_buf.size() - m_pos >= 2 && m_buf[m_pos] == '#') {
                std::size_t d = static_cast<std::size_t>(m_buf[m_pos + 1] - '0');
                if (m_buf.size() - m_pos >= 2 + d) {
                    std::size_t len = std::stoul(m_buf.substr(m_pos + 2, d));
                    if (m_buf.size() - m_pos >= 2 + d + len + 1) {
                        data = m_buf.data() + m_pos + 2 + d;
                        size = len;
                        m_pos += 2 + d + len + 1;
                        return true;
                    }
                }
            } else if (m_buf.size() > m_pos) {
                return false; // a text line: an error answer is not expected here
            }
            if (m_pos > 0) {
                m_buf.erase(0, m_pos);
                m_pos = 0;
            }
            char tmp[65536];
            ssize_t n = ::recv(m_fd, tmp, sizeof tmp, 0);
            if (n <= 0)
                return false;
            m_buf.append(tmp, static_cast<std::size_t>(n));
        }
    }

private:
    int m_fd;
    std::string m_buf;
    std::size_t m_pos = 0;
};

void sendAll(int fd, const std::string &s)
{
    std::size_t off = 0;
    while (off < s.size()) {
        ssize_t n = ::send(fd, s.data() + off, s.size() - off, MSG_NOSIGNAL);
        if (n <= 0)
            return;
        off += static_cast<std::size_t>(n);
    }
}

std::uint64_t seqOf(const char *data)
{
    std::uint64_t seq = 0;
    std::memcpy(&seq, data + 8, sizeof seq);
    return seq;
}

// Baseline server: answers every line with the same 640-byte frame block.
class EchoServer {
public:
    EchoServer()
    {
        m_listen = ::socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        ::bind(m_listen, reinterpret_cast<sockaddr *>(&a), sizeof a);
        ::listen(m_listen, 1);
        socklen_t len = sizeof a;
        getsockname(m_listen, reinterpret_cast<sockaddr *>(&a), &len);
        port = ntohs(a.sin_port);
        m_thread = std::thread([this] { serve(); });
    }
    ~EchoServer()
    {
        ::shutdown(m_listen, SHUT_RDWR);
        ::close(m_listen);
        if (m_thread.joinable())
            m_thread.join();
    }
    uint16_t port = 0;

private:
    void serve()
    {
        int fd = ::accept(m_listen, nullptr, nullptr);
        if (fd < 0)
            return;
        int one = 1;
        setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
        std::string block = "#3" + std::to_string(kFrameBytes) + std::string(kFrameBytes, '\0') + "\n";
        std::memcpy(block.data() + 2 + 3, "RLF1", 4);
        char buf[65536];
        std::string out;
        while (true) {
            ssize_t n = ::recv(fd, buf, sizeof buf, 0);
            if (n <= 0)
                break;
            out.clear();
            for (ssize_t i = 0; i < n; ++i) {
                if (buf[i] == '\n')
                    out += block;
            }
            sendAll(fd, out);
        }
        ::close(fd);
    }
    int m_listen = -1;
    std::thread m_thread;
};

// Pipelined FETCh over `fd` for `seconds`; returns frames delivered, gaps (missed seqs) in `gaps`.
std::uint64_t pipelinedFetch(int fd, double seconds, std::uint64_t &gaps, bool checkSeq)
{
    BlockReader reader(fd);
    const char *data = nullptr;
    std::size_t size = 0;
    sendAll(fd, "FETC:IF?\n");
    if (!reader.next(data, size))
        return 0;
    std::uint64_t last = checkSeq ? seqOf(data) : 0;
    std::uint64_t nextAfter = last;
    std::string burst;
    for (int k = 0; k < kDepth; ++k)
        burst += "FETC:IF? " + std::to_string(nextAfter++) + "\n";
    sendAll(fd, burst);
    std::uint64_t frames = 0;
    gaps = 0;
    auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    int inFlight = kDepth;
    while (inFlight > 0) {
        if (!reader.next(data, size))
            break;
        --inFlight;
        if (checkSeq) {
            std::uint64_t seq = seqOf(data);
            if (seq > last) {
                gaps += seq - last - 1;
                last = seq;
                ++frames;
                nextAfter = std::max(nextAfter, last);
            }
        } else {
            ++frames;
        }
        if (std::chrono::steady_clock::now() < end) {
            sendAll(fd, "FETC:IF? " + std::to_string(nextAfter++) + "\n");
            ++inFlight;
        }
    }
    return frames;
}

void BM_DriverPipelinedFetch(benchmark::State &state)
{
    // Baseline first, in the same run.
    double baselineFps = 0;
    {
        EchoServer echo;
        int fd = connectLoopback(echo.port);
        std::uint64_t gaps = 0;
        auto t0 = std::chrono::steady_clock::now();
        std::uint64_t n = pipelinedFetch(fd, 1.0, gaps, false);
        baselineFps = static_cast<double>(n) / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ::close(fd);
    }
    radar::server::ServerOptions o;
    o.host = "127.0.0.1";
    o.port = 0;
    o.backend = "sim";
    o.fast = true;
    o.quiet = true;
    radar::server::RadarServer server(o);
    std::string error;
    if (!server.start(error)) {
        state.SkipWithError(error.c_str());
        return;
    }
    int fd = connectLoopback(server.port());
    sendAll(fd, "INIT:CONT ON\n");
    std::uint64_t frames = 0, gaps = 0;
    double seconds = 0;
    for (auto _ : state) {
        std::uint64_t g = 0;
        auto t0 = std::chrono::steady_clock::now();
        frames += pipelinedFetch(fd, 1.0, g, true);
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        gaps += g;
    }
    ::close(fd);
    double fps = static_cast<double>(frames) / seconds;
    state.counters["frames_per_s"] = fps;
    state.counters["gaps"] = static_cast<double>(gaps);
    state.counters["baseline_fps"] = baselineFps;
    state.counters["vs_baseline"] = baselineFps > 0 ? fps / baselineFps : 0;
}

} // namespace

BENCHMARK(BM_DriverPipelinedFetch)->Unit(benchmark::kSecond)->Iterations(3)->UseRealTime();
