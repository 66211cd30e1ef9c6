#include "testserver.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

namespace radar::test {

RawConnection::RawConnection(uint16_t port)
{
    m_fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(m_fd, reinterpret_cast<sockaddr *>(&a), sizeof a) != 0) {
        ::close(m_fd);
        m_fd = -1;
    }
}

RawConnection::~RawConnection()
{
    if (m_fd >= 0)
        ::close(m_fd);
}

void RawConnection::write(const std::string &bytes)
{
    std::size_t off = 0;
    while (off < bytes.size() && m_fd >= 0) {
        ssize_t n = ::send(m_fd, bytes.data() + off, bytes.size() - off, MSG_NOSIGNAL);
        if (n <= 0)
            return;
        off += static_cast<std::size_t>(n);
    }
}

bool RawConnection::fill(int timeoutMs)
{
    pollfd p{m_fd, POLLIN, 0};
    if (::poll(&p, 1, timeoutMs) != 1)
        return false;
    char buf[65536];
    ssize_t n = ::recv(m_fd, buf, sizeof buf, 0);
    if (n <= 0)
        return false;
    m_buf.append(buf, static_cast<std::size_t>(n));
    return true;
}

bool RawConnection::read(std::string &out, int timeoutMs)
{
    out.clear();
    while (true) {
        if (!m_buf.empty() && m_buf[0] == '#' && m_buf.size() >= 2) {
            std::size_t d = static_cast<std::size_t>(m_buf[1] - '0');
            if (m_buf.size() >= 2 + d) {
                std::size_t len = std::stoul(m_buf.substr(2, d));
                if (m_buf.size() >= 2 + d + len + 1) {
                    out = m_buf.substr(2 + d, len);
                    m_buf.erase(0, 2 + d + len + 1);
                    return true;
                }
            }
        } else if (!m_buf.empty() && m_buf[0] != '#') {
            auto lf = m_buf.find('\n');
            if (lf != std::string::npos) {
                out = m_buf.substr(0, lf);
                m_buf.erase(0, lf + 1);
                return true;
            }
        }
        if (!fill(timeoutMs))
            return false;
    }
}

bool RawConnection::closedByPeer(int timeoutMs)
{
    while (true) {
        pollfd p{m_fd, POLLIN, 0};
        if (::poll(&p, 1, timeoutMs) != 1)
            return false;
        char buf[65536];
        ssize_t n = ::recv(m_fd, buf, sizeof buf, 0);
        if (n <= 0)
            return true;
    }
}

void RawConnection::abortWithReset()
{
    linger l{1, 0};
    setsockopt(m_fd, SOL_SOCKET, SO_LINGER, &l, sizeof l);
    ::close(m_fd);
    m_fd = -1;
}

int errorCode(const std::string &line)
{
    auto comma = line.find(',');
    if (comma == std::string::npos)
        return 1;
    try {
        return std::stoi(line.substr(0, comma));
    } catch (...) {
        return 1;
    }
}

} // namespace radar::test
