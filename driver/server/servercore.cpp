#include "servercore.h"

#include "parameters.h"
#include "radar/version.h"

#include <arpa/inet.h>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <limits>
#include <optional>
#include <fstream>
#include <iostream>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <unistd.h>

#include <vector>

namespace radar::server {

namespace {

std::string peerName(const sockaddr_storage &addr)
{
    char host[INET6_ADDRSTRLEN] = "?";
    uint16_t port = 0;
    if (addr.ss_family == AF_INET) {
        auto *a = reinterpret_cast<const sockaddr_in *>(&addr);
        inet_ntop(AF_INET, &a->sin_addr, host, sizeof host);
        port = ntohs(a->sin_port);
    } else if (addr.ss_family == AF_INET6) {
        auto *a = reinterpret_cast<const sockaddr_in6 *>(&addr);
        inet_ntop(AF_INET6, &a->sin6_addr, host, sizeof host);
        port = ntohs(a->sin6_port);
    }
    return std::string(host) + ":" + std::to_string(port);
}

} // namespace

ServerCore::ServerCore(const ServerOptions &options) : m_options(options) {}

ServerCore::~ServerCore()
{
    stop();
}

void ServerCore::log(const std::string &line) const
{
    if (m_options.quiet)
        return;
    std::time_t t = std::time(nullptr);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
    std::cerr << "lambda-radard " << stamp << ": " << line << std::endl;
}

bool ServerCore::loadToken(std::string &error)
{
    if (m_options.tokenFile.empty())
        return true;
    std::ifstream in(m_options.tokenFile);
    if (!in) {
        error = "cannot read token file " + m_options.tokenFile;
        return false;
    }
    std::string line;
    std::getline(in, line);
    auto first = line.find_first_not_of(" \t\r\n");
    auto last = line.find_last_not_of(" \t\r\n");
    if (first == std::string::npos) {
        error = "token file " + m_options.tokenFile + " is empty; its first line must hold the token";
        return false;
    }
    m_shared.token = line.substr(first, last - first + 1);
    return true;
}

bool ServerCore::openListener(std::string &error)
{
    addrinfo hints{};
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
    addrinfo *res = nullptr;
    std::string port = std::to_string(m_options.port);
    int rc = getaddrinfo(m_options.host.empty() ? nullptr : m_options.host.c_str(), port.c_str(), &hints, &res);
    if (rc != 0) {
        error = "cannot resolve listen address " + m_options.host + ": " + gai_strerror(rc);
        return false;
    }
    std::string lastError = "no address";
    for (addrinfo *ai = res; ai; ai = ai->ai_next) {
        int fd = ::socket(ai->ai_family, ai->ai_socktype | SOCK_CLOEXEC | SOCK_NONBLOCK, ai->ai_protocol);
        if (fd < 0)
            continue;
        int one = 1;
        setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
        if (::bind(fd, ai->ai_addr, ai->ai_addrlen) == 0 && ::listen(fd, 64) == 0) {
            sockaddr_storage bound{};
            socklen_t len = sizeof bound;
            getsockname(fd, reinterpret_cast<sockaddr *>(&bound), &len);
            std::string name = peerName(bound);
            m_port = static_cast<uint16_t>(std::stoi(name.substr(name.rfind(':') + 1)));
            m_host = m_options.host;
            m_listenFd = fd;
            freeaddrinfo(res);
            return true;
        }
        lastError = std::strerror(errno);
        ::close(fd);
    }
    freeaddrinfo(res);
    error = "cannot listen on " + m_options.host + ":" + port + ": " + lastError;
    return false;
}

bool ServerCore::start(std::string &error)
{
    if (!loadToken(error))
        return false;
    BackendOptions bo;
    bo.kind = m_options.backend;
    bo.scenePath = m_options.scenePath;
    bo.recordingPath = m_options.recordingPath;
    bo.spiDevice = m_options.spiDevice;
    bo.fast = m_options.fast;
#ifdef RADAR_SOURCE_DIR_DEFAULT
    bo.sourceDir = RADAR_SOURCE_DIR_DEFAULT;
#endif
    auto backend = makeBackend(bo, error);
    if (!backend)
        return false;
    m_engine = std::make_unique<AcquisitionEngine>(std::move(backend), m_options.fast, m_options.ringFrames, m_options.ringBytes);
    m_engine->setSimulatedTime(m_options.simulatedTime);
    m_engine->setPaceToReaders(m_options.paceToReaders);
    m_shared.engine = m_engine.get();
    m_shared.identity = std::string(kProjectName) + "," + m_engine->backend().model() + "," + m_engine->backend().serial() + "," + kVersion;
    m_shared.log = [this](const std::string &line) { log(line); };
    m_tasks = std::make_unique<TaskWorker>([this] { wake(); });
    m_shared.tasks = m_tasks.get();
    m_handler = std::make_unique<CommandHandler>(m_shared);
    if (!openListener(error))
        return false;
    m_wakeFd = eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
    if (m_wakeFd < 0) {
        error = std::string("cannot create eventfd: ") + std::strerror(errno);
        return false;
    }
    m_engine->setFrameListener([this] { wake(); });
    if (!m_engine->start(error)) {
        error = "backend " + m_options.backend + ": " + error;
        return false;
    }
    m_running = true;
    m_thread = std::thread([this] { loop(); });
    return true;
}

void ServerCore::stop()
{
    m_stopRequested = true;
    if (m_wakeFd >= 0) {
        std::uint64_t one = 1;
        [[maybe_unused]] auto n = ::write(m_wakeFd, &one, sizeof one);
    }
    if (m_thread.joinable())
        m_thread.join();
    if (m_tasks)
        m_tasks->stop(); // before the engine: a job may be using its backend
    if (m_engine) {
        m_engine->setFrameListener({});
        m_engine->stop();
    }
    for (auto &[id, conn] : m_connections)
        ::close(conn->fd);
    m_connections.clear();
    if (m_listenFd >= 0)
        ::close(m_listenFd);
    if (m_wakeFd >= 0)
        ::close(m_wakeFd);
    m_listenFd = m_wakeFd = -1;
    m_running = false;
}

void ServerCore::wake()
{
    if (m_wakeFd < 0)
        return;
    if (m_wakePending.exchange(true))
        return;
    std::uint64_t one = 1;
    [[maybe_unused]] auto n = ::write(m_wakeFd, &one, sizeof one);
}

int ServerCore::pollTimeoutMs() const
{
    double now = m_engine->nowS();
    double next = now + 1.0;
    for (const auto &[id, conn] : m_connections) {
        if (conn->wait.kind != Wait::Kind::None)
            next = std::min(next, conn->wait.deadlineS);
        if (authPending(*conn))
            next = std::min(next, conn->connectedS + m_options.authTimeoutS);
    }
    double ms = (next - now) * 1000.0;
    return ms <= 0 ? 0 : static_cast<int>(ms) + 1;
}

void ServerCore::loop()
{
    std::vector<pollfd> fds;
    std::vector<std::uint64_t> ids;
    while (!m_stopRequested) {
        fds.clear();
        ids.clear();
        fds.push_back({m_listenFd, POLLIN, 0});
        fds.push_back({m_wakeFd, POLLIN, 0});
        for (auto &[id, conn] : m_connections) {
            short events = 0;
            if (!conn->closing && !conn->eof && conn->input.size() - conn->inputPos < kInputHighWater && conn->outputBytes < kOutputHighWater)
                events |= POLLIN;
            if (!conn->output.empty())
                events |= POLLOUT;
            fds.push_back({conn->fd, events, 0});
            ids.push_back(id);
        }
        int n = ::poll(fds.data(), fds.size(), pollTimeoutMs());
        if (n < 0 && errno != EINTR) {
            log(std::string("poll failed: ") + std::strerror(errno));
            break;
        }
        if (fds[1].revents & POLLIN) {
            std::uint64_t v;
            [[maybe_unused]] auto r = ::read(m_wakeFd, &v, sizeof v);
            m_wakePending = false;
        }
        if (fds[0].revents & POLLIN)
            acceptClients();
        for (std::size_t i = 0; i < ids.size(); ++i) {
            auto it = m_connections.find(ids[i]);
            if (it == m_connections.end())
                continue;
            Connection &conn = *it->second;
            short re = fds[i + 2].revents;
            if ((re & POLLERR) || ((re & POLLHUP) && conn.eof)) {
                closeConnection(ids[i], "disconnected");
                continue;
            }
            if (re & (POLLIN | POLLHUP))
                readClient(conn);
            if (m_connections.count(ids[i]) && !conn.output.empty())
                flush(conn);
        }
        resumeWaits();
        reportReaders();
        closeUnauthenticated();
        // Connections marked closing (dropped, or done after EOF) leave once their output went out.
        std::vector<std::uint64_t> done;
        double now = m_engine->nowS();
        std::size_t queued = 0;
        for (auto &[id, conn] : m_connections) {
            dropStalled(*conn, now);
            queued += conn->outputBytes;
            bool idle = conn->wait.kind == Wait::Kind::None && conn->unitIndex >= conn->units.size() && conn->inputPos >= conn->input.size();
            if ((conn->closing || (conn->eof && idle)) && conn->output.empty())
                done.push_back(id);
        }
        m_queuedOutputBytes = queued;
        for (auto id : done)
            closeConnection(id, "closed");
        m_connectionCount = m_connections.size();
    }
}

void ServerCore::acceptClients()
{
    while (true) {
        sockaddr_storage addr{};
        socklen_t len = sizeof addr;
        int fd = ::accept4(m_listenFd, reinterpret_cast<sockaddr *>(&addr), &len, SOCK_NONBLOCK | SOCK_CLOEXEC);
        if (fd < 0)
            return;
        if (m_connections.size() >= m_options.maxClients) {
            static const char msg[] = "-200,\"Execution error; too many clients connected\"\n";
            [[maybe_unused]] auto n = ::send(fd, msg, sizeof msg - 1, MSG_NOSIGNAL | MSG_DONTWAIT);
            ::close(fd);
            log("refused a client from " + peerName(addr) + ": " + std::to_string(m_options.maxClients) + " already connected");
            continue;
        }
        int one = 1;
        setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
        auto conn = std::make_unique<Connection>();
        conn->fd = fd;
        conn->id = m_nextId++;
        conn->peer = peerName(addr);
        conn->lastProgressS = m_engine->nowS();
        conn->connectedS = m_engine->nowS();
        log("client " + std::to_string(conn->id) + " connected from " + conn->peer);
        m_connections.emplace(conn->id, std::move(conn));
    }
}

void ServerCore::readClient(Connection &conn)
{
    char buf[65536];
    ssize_t n = ::recv(conn.fd, buf, sizeof buf, MSG_DONTWAIT);
    if (n == 0) {
        // The peer finished sending (it may still read): answer what it sent, then close.
        conn.eof = true;
        pump(conn);
        return;
    }
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
        closeConnection(conn.id, "connection error");
        return;
    }
    if (n < 0)
        return;
    if (conn.inputPos > 0 && conn.inputPos == conn.input.size()) {
        conn.input.clear();
        conn.inputPos = 0;
    }
    conn.input.append(buf, static_cast<std::size_t>(n));
    pump(conn);
}

void ServerCore::pump(Connection &conn)
{
    // The cap is checked before every unit, not after the message: a message of a thousand
    // fetches (or a pipeline of them) cannot queue more than the cap and one answer.
    while (conn.wait.kind == Wait::Kind::None && !conn.closing && conn.outputBytes < kOutputHighWater) {
        if (conn.unitIndex < conn.units.size()) {
            protocol::ProgramUnit unit = std::move(conn.units[conn.unitIndex++]);
            m_handler->execute(conn, std::move(unit));
            continue;
        }
        if (conn.inputPos >= conn.input.size())
            break;
        std::size_t used = 0;
        protocol::FramedMessage msg;
        bool got = conn.framer.next(std::string_view(conn.input).substr(conn.inputPos), used, msg);
        conn.inputPos += used;
        if (!got)
            break;
        conn.path.clear(); // every program message starts at the root
        conn.units.clear();
        conn.unitIndex = 0;
        if (msg.overrun)
            conn.errors.push(protocol::code::InputBufferOverrun,
                             "Input buffer overrun; program message longer than 64 KiB (4 MiB for SIMulation:SCENe) discarded");
        else if (msg.text.size() > protocol::MessageFramer::kMaxMessage)
            parseOffThread(conn, std::move(msg.text));
        else
            conn.units = protocol::parseMessage(msg.text);
    }
    if (conn.inputPos > 0 && conn.inputPos >= conn.input.size() / 2) {
        conn.input.erase(0, conn.inputPos);
        conn.inputPos = 0;
    }
    noteOutput(conn);
    if (conn.outputBytes > m_options.clientQueueBytes) {
        log("client " + std::to_string(conn.id) + " dropped: " + std::to_string(conn.outputBytes) + " bytes of answers unread");
        conn.output.clear();
        conn.outputBytes = 0;
        conn.closing = true;
    }
}

// Only a SIMulation:SCENe message can be longer than 64 KiB. Parsing one copies its megabytes,
// which on fresh pages takes tens of ms: the task worker parses (and frees) it while the
// connection waits for its units.
void ServerCore::parseOffThread(Connection &conn, std::string message)
{
    auto text = std::make_shared<std::string>(std::move(message));
    auto units = std::make_shared<std::vector<protocol::ProgramUnit>>();
    conn.wait = {};
    conn.wait.kind = Wait::Kind::Task;
    conn.wait.header = "program message";
    conn.wait.deadlineS = std::numeric_limits<double>::infinity();
    conn.wait.parsed = units;
    conn.wait.task = m_tasks->submit([text, units] {
        *units = protocol::parseMessage(*text);
        text->clear();
        text->shrink_to_fit();
        return protocol::ScpiError{};
    });
}

void ServerCore::flush(Connection &conn)
{
    while (!conn.output.empty()) {
        iovec iov[64];
        int count = 0;
        std::size_t offset = conn.outputOffset;
        for (auto it = conn.output.begin(); it != conn.output.end() && count < 64; ++it, ++count) {
            iov[count].iov_base = const_cast<char *>((*it)->data()) + offset;
            iov[count].iov_len = (*it)->size() - offset;
            offset = 0;
        }
        msghdr msg{};
        msg.msg_iov = iov;
        msg.msg_iovlen = static_cast<std::size_t>(count);
        ssize_t n = ::sendmsg(conn.fd, &msg, MSG_NOSIGNAL | MSG_DONTWAIT);
        if (n < 0) {
            if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)
                closeConnection(conn.id, "send failed");
            return;
        }
        auto sent = static_cast<std::size_t>(n);
        conn.outputBytes -= sent;
        if (sent > 0)
            conn.lastProgressS = m_engine->nowS();
        while (sent > 0) {
            std::size_t left = conn.output.front()->size() - conn.outputOffset;
            if (sent >= left) {
                sent -= left;
                conn.output.pop_front();
                conn.outputOffset = 0;
            } else {
                conn.outputOffset += sent;
                sent = 0;
            }
        }
    }
}

void ServerCore::resumeWaits()
{
    double now = m_engine->nowS();
    std::vector<std::uint64_t> ids;
    for (auto &[id, conn] : m_connections)
        ids.push_back(id);
    for (auto id : ids) {
        auto it = m_connections.find(id);
        if (it == m_connections.end())
            continue;
        Connection &conn = *it->second;
        if (conn.wait.kind == Wait::Kind::None && conn.inputPos >= conn.input.size() && conn.unitIndex >= conn.units.size())
            continue;
        if (conn.wait.kind != Wait::Kind::None && !m_handler->resume(conn, now))
            continue;
        pump(conn);
        if (m_connections.count(id) && !conn.output.empty())
            flush(conn);
    }
}

// With pacing to readers: the slowest streaming reader that asked within kReaderActiveS.
void ServerCore::reportReaders()
{
    if (!m_engine->pacesToReaders())
        return;
    const double now = m_engine->nowS();
    std::optional<std::uint64_t> floor;
    for (const auto &[id, conn] : m_connections)
        if (conn->reader && now - conn->lastReadS <= AcquisitionEngine::kReaderActiveS)
            floor = floor ? std::min(*floor, conn->readSeq) : conn->readSeq;
    m_engine->setReaderFloor(floor);
}

bool ServerCore::authPending(const Connection &conn) const
{
    return !m_shared.token.empty() && !conn.authenticated;
}

// With a token set, a connection that has not authenticated in time is closed (protocol.md,
// Access): otherwise idle unauthenticated connections could take every client slot.
void ServerCore::closeUnauthenticated()
{
    double now = m_engine->nowS();
    std::vector<std::uint64_t> late;
    for (auto &[id, conn] : m_connections) {
        if (authPending(*conn) && now - conn->connectedS >= m_options.authTimeoutS)
            late.push_back(id);
    }
    std::string why = "closed: not authenticated within " + protocol::formatNumber(m_options.authTimeoutS) + " s";
    for (auto id : late)
        closeConnection(id, why.c_str());
}

void ServerCore::noteOutput(const Connection &conn)
{
    if (conn.outputBytes > m_peakOutputBytes.load(std::memory_order_relaxed))
        m_peakOutputBytes = conn.outputBytes;
}

// A client that reads nothing while its answers wait is dropped after a while: it cannot make
// the server hold more than the cap, but it must not keep its slot for ever either.
void ServerCore::dropStalled(Connection &conn, double nowS)
{
    if (conn.output.empty() || conn.closing) {
        conn.lastProgressS = nowS;
        return;
    }
    if (nowS - conn.lastProgressS < m_options.stalledClientTimeoutS)
        return;
    log("client " + std::to_string(conn.id) + " dropped: read nothing of " + std::to_string(conn.outputBytes) + " bytes of answers in " +
        protocol::formatNumber(m_options.stalledClientTimeoutS) + " s");
    conn.output.clear();
    conn.outputBytes = 0;
    conn.outputOffset = 0;
    conn.closing = true;
}

ServerStats ServerCore::stats() const
{
    ServerStats s;
    s.outputCapBytes = kOutputHighWater;
    s.peakOutputBytes = m_peakOutputBytes;
    s.queuedOutputBytes = m_queuedOutputBytes;
    s.connections = m_connectionCount;
    if (m_engine) {
        s.ringFrames = m_engine->ring().size();
        s.ringBytes = m_engine->ring().bytes();
        s.acquisitions = m_engine->acquisitions();
        s.heldBackForReaders = m_engine->framesHeldBackFor();
    }
    return s;
}

void ServerCore::closeConnection(std::uint64_t id, const char *why)
{
    auto it = m_connections.find(id);
    if (it == m_connections.end())
        return;
    if (m_shared.lockHolder == id) {
        m_shared.lockHolder = 0;
        log("client " + std::to_string(id) + " released the lock by closing");
    }
    ::close(it->second->fd);
    log("client " + std::to_string(id) + " " + why);
    m_connections.erase(it);
}

} // namespace radar::server
