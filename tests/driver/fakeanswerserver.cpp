#include "fakeanswerserver.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

namespace radar::test {

FakeAnswerServer::FakeAnswerServer(Responder responder) : m_responder(std::move(responder))
{
    m_listenFd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = 0;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    if (::bind(m_listenFd, reinterpret_cast<sockaddr *>(&a), sizeof a) == 0 && ::listen(m_listenFd, 8) == 0 &&
        ::getsockname(m_listenFd, reinterpret_cast<sockaddr *>(&a), &len) == 0)
        m_port = ntohs(a.sin_port);
    m_thread = std::thread([this] { run(); });
}

FakeAnswerServer::~FakeAnswerServer()
{
    m_stop = true;
    m_thread.join();
    ::close(m_listenFd);
}

std::vector<std::string> FakeAnswerServer::lines() const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_lines;
}

FakeAnswerServer::Reply FakeAnswerServer::identity()
{
    return {"IGEP,Lambda-FAKE,0,test\n0,\"No error\"\n", false};
}

FakeAnswerServer::Reply FakeAnswerServer::noError()
{
    return {"0,\"No error\"\n", false};
}

// One connection at a time, polled in short steps so that the destructor is never kept waiting.
void FakeAnswerServer::run()
{
    while (!m_stop) {
        pollfd p{m_listenFd, POLLIN, 0};
        if (::poll(&p, 1, 20) != 1)
            continue;
        int fd = ::accept4(m_listenFd, nullptr, nullptr, SOCK_CLOEXEC);
        if (fd < 0)
            continue;
        ++m_connections;
        serve(fd);
        ::close(fd);
    }
}

void FakeAnswerServer::serve(int fd)
{
    std::string buffer;
    while (!m_stop) {
        pollfd p{fd, POLLIN, 0};
        if (::poll(&p, 1, 20) != 1)
            continue;
        char chunk[4096];
        ssize_t n = ::recv(fd, chunk, sizeof chunk, 0);
        if (n <= 0)
            return;
        buffer.append(chunk, static_cast<std::size_t>(n));
        std::size_t lf;
        while ((lf = buffer.find('\n')) != std::string::npos) {
            std::string line = buffer.substr(0, lf);
            buffer.erase(0, lf + 1);
            {
                std::lock_guard<std::mutex> lock(m_mutex);
                m_lines.push_back(line);
            }
            Reply r = m_responder(line);
            std::size_t off = 0;
            while (off < r.bytes.size()) {
                ssize_t w = ::send(fd, r.bytes.data() + off, r.bytes.size() - off, MSG_NOSIGNAL);
                if (w <= 0)
                    return;
                off += static_cast<std::size_t>(w);
            }
            if (r.close)
                return;
        }
    }
}

} // namespace radar::test
