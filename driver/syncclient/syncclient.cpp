#include "syncclient.h"

#include "framecodec.h"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

namespace radar::client {

namespace {

// A line `<code>,"<message>"` from SYSTem:ERRor?; sets code.
bool parseErrorLine(const std::string &line, int &code)
{
    auto comma = line.find(',');
    if (comma == std::string::npos || comma == 0 || comma + 1 >= line.size() || line[comma + 1] != '"')
        return false;
    char *end = nullptr;
    long v = std::strtol(line.c_str(), &end, 10);
    if (end != line.c_str() + comma)
        return false;
    code = static_cast<int>(v);
    return true;
}

bool isQuery(const std::string &line)
{
    auto end = line.find_first_of(" \t");
    std::string header = line.substr(0, end);
    return !header.empty() && header.back() == '?';
}

} // namespace

bool splitHostPort(const std::string &hostPort, std::string &host, std::uint16_t &port, std::string &error)
{
    auto colon = hostPort.rfind(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == hostPort.size()) {
        error = "expected HOST:PORT, got \"" + hostPort + "\"";
        return false;
    }
    std::string p = hostPort.substr(colon + 1);
    if (p.find_first_not_of("0123456789") != std::string::npos || p.size() > 5 || std::stol(p) > 65535 || std::stol(p) == 0) {
        error = "port must be a number from 1 to 65535, got \"" + p + "\"";
        return false;
    }
    host = hostPort.substr(0, colon);
    if (host.size() > 2 && host.front() == '[' && host.back() == ']')
        host = host.substr(1, host.size() - 2);
    port = static_cast<std::uint16_t>(std::stol(p));
    return true;
}

SyncClient::SyncClient(SyncClient &&other) noexcept
    : m_fd(other.m_fd), m_timeoutMs(other.m_timeoutMs), m_reader(std::move(other.m_reader))
{
    other.m_fd = -1;
    other.m_reader.clear();
}

SyncClient &SyncClient::operator=(SyncClient &&other) noexcept
{
    if (this != &other) {
        close();
        m_fd = other.m_fd;
        m_timeoutMs = other.m_timeoutMs;
        m_reader = std::move(other.m_reader);
        other.m_fd = -1;
        other.m_reader.clear();
    }
    return *this;
}

SyncClient::~SyncClient()
{
    close();
}

void SyncClient::close()
{
    if (m_fd >= 0)
        ::close(m_fd);
    m_fd = -1;
    m_reader.clear();
}

bool SyncClient::connect(const std::string &hostPort, int timeoutMs, std::string &error)
{
    close();
    std::string host;
    std::uint16_t port = 0;
    if (!splitHostPort(hostPort, host, port, error))
        return false;
    m_timeoutMs = std::max(timeoutMs, 5000);
    addrinfo hints{};
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    addrinfo *res = nullptr;
    int rc = getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &res);
    if (rc != 0) {
        error = "cannot resolve " + host + ": " + gai_strerror(rc);
        return false;
    }
    error = "cannot connect to " + hostPort;
    for (addrinfo *ai = res; ai; ai = ai->ai_next) {
        int fd = ::socket(ai->ai_family, ai->ai_socktype | SOCK_CLOEXEC | SOCK_NONBLOCK, ai->ai_protocol);
        if (fd < 0)
            continue;
        int r = ::connect(fd, ai->ai_addr, ai->ai_addrlen);
        if (r < 0 && errno == EINPROGRESS) {
            pollfd p{fd, POLLOUT, 0};
            r = ::poll(&p, 1, timeoutMs) == 1 ? 0 : -1;
            int soerr = 0;
            socklen_t len = sizeof soerr;
            if (r == 0 && (getsockopt(fd, SOL_SOCKET, SO_ERROR, &soerr, &len) < 0 || soerr != 0)) {
                errno = soerr;
                r = -1;
            } else if (r < 0) {
                errno = ETIMEDOUT;
            }
        }
        if (r == 0) {
            int one = 1;
            setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
            m_fd = fd;
            freeaddrinfo(res);
            error.clear();
            return true;
        }
        error = "cannot connect to " + hostPort + ": " + std::strerror(errno);
        ::close(fd);
    }
    freeaddrinfo(res);
    return false;
}

bool SyncClient::sendLine(const std::string &line, std::string &error)
{
    if (m_fd < 0) {
        error = "not connected";
        return false;
    }
    std::string data = line + "\n";
    std::size_t off = 0;
    while (off < data.size()) {
        ssize_t n = ::send(m_fd, data.data() + off, data.size() - off, MSG_NOSIGNAL);
        if (n < 0) {
            if (errno == EAGAIN || errno == EWOULDBLOCK) {
                pollfd p{m_fd, POLLOUT, 0};
                if (::poll(&p, 1, m_timeoutMs) != 1) {
                    error = "timed out sending to the server";
                    return false;
                }
                continue;
            }
            if (errno == EINTR)
                continue;
            error = std::string("send failed: ") + std::strerror(errno);
            close();
            return false;
        }
        off += static_cast<std::size_t>(n);
    }
    return true;
}

bool SyncClient::fill(std::string &error)
{
    pollfd p{m_fd, POLLIN, 0};
    int r = ::poll(&p, 1, m_timeoutMs);
    if (r <= 0) {
        error = r == 0 ? "timed out waiting for the server's answer (" + std::to_string(m_timeoutMs) + " ms)" : std::string("poll failed");
        return false;
    }
    char buf[65536];
    ssize_t n = ::recv(m_fd, buf, sizeof buf, 0);
    if (n <= 0) {
        error = n == 0 ? "the server closed the connection" : std::string("receive failed: ") + std::strerror(errno);
        const std::string cut = m_reader.cutOffDescription();
        if (!cut.empty())
            error += " (" + cut + ")";
        close();
        return false;
    }
    m_reader.append(buf, static_cast<std::size_t>(n));
    return true;
}

bool SyncClient::readResponse(std::string &response, bool &isBlock, std::string &error, wire::AnswerKind kind)
{
    response.clear();
    isBlock = false;
    while (true) {
        if (m_fd < 0) {
            error = "not connected";
            return false;
        }
        switch (m_reader.next(kind, response)) {
        case wire::AnswerReader::Result::Text:
            return true;
        case wire::AnswerReader::Result::Block:
            isBlock = true;
            return true;
        case wire::AnswerReader::Result::Malformed:
            error = m_reader.error();
            close();
            return false;
        case wire::AnswerReader::Result::Incomplete:
            if (!fill(error))
                return false;
            break;
        }
    }
}

bool SyncClient::finishWithError(std::string &error)
{
    std::string line;
    bool block = false;
    if (!readResponse(line, block, error, wire::AnswerKind::Text))
        return false;
    int code = 0;
    if (block || !parseErrorLine(line, code)) {
        error = "unexpected answer from the server: " + line.substr(0, 80);
        return false;
    }
    if (code != 0) {
        error = line;
        return false;
    }
    return true;
}

bool SyncClient::command(const std::string &line, std::string &error)
{
    if (isQuery(line)) {
        error = "\"" + line + "\" is a query; use query()";
        return false;
    }
    if (!sendLine(line + ";:SYST:ERR?", error))
        return false;
    return finishWithError(error);
}

bool SyncClient::query(const std::string &line, std::string &answer, std::string &error)
{
    if (!isQuery(line)) {
        error = "\"" + line + "\" is not a query (no '?' at the end of its header)";
        return false;
    }
    if (!sendLine(line + ";:SYST:ERR?", error))
        return false;
    bool block = false;
    if (!readResponse(answer, block, error, wire::answerKindOf(line)))
        return false;
    int code = 0;
    // A failed query sends nothing: then the first answer is SYST:ERR?'s, with the error.
    if (!block && parseErrorLine(answer, code) && code != 0) {
        error = answer;
        answer.clear();
        return false;
    }
    return finishWithError(error);
}

bool SyncClient::queryFrame(const std::string &line, radar::Frame &frame, std::string &error)
{
    std::string answer;
    if (!query(line, answer, error))
        return false;
    std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t *>(answer.data()), answer.size());
    if (!decodeFrame(bytes, frame, error)) {
        error = "bad frame from the server: " + error;
        return false;
    }
    return true;
}

} // namespace radar::client
