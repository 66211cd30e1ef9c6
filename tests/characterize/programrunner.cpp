#include "programrunner.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <fstream>
#include <poll.h>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace radar::test {

namespace {

pid_t spawn(const std::string &path, const std::vector<std::string> &args, int in, int out, int err)
{
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::dup2(in, 0);
        ::dup2(out, 1);
        ::dup2(err, 2);
        for (int fd = 3; fd < 256; ++fd)
            ::close(fd);
        std::vector<char *> argv;
        argv.push_back(const_cast<char *>(path.c_str()));
        for (const auto &a : args)
            argv.push_back(const_cast<char *>(a.c_str()));
        argv.push_back(nullptr);
        ::execv(path.c_str(), argv.data());
        ::_exit(127);
    }
    return pid;
}

// Reads both pipes until the process ends or the deadline passes.
ProgramResult collect(pid_t pid, int outFd, int errFd, double timeoutS)
{
    ProgramResult r;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutS);
    bool outOpen = true, errOpen = true;
    char buf[65536];
    while (outOpen || errOpen) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
        if (left <= 0) {
            ::kill(pid, SIGKILL);
            break;
        }
        pollfd p[2] = {{outOpen ? outFd : -1, POLLIN, 0}, {errOpen ? errFd : -1, POLLIN, 0}};
        if (::poll(p, 2, static_cast<int>(std::min<long long>(left, 1000))) <= 0)
            continue;
        for (int i = 0; i < 2; ++i) {
            if (!(p[i].revents & (POLLIN | POLLHUP | POLLERR)))
                continue;
            const ssize_t n = ::read(p[i].fd, buf, sizeof buf);
            bool &open = i == 0 ? outOpen : errOpen;
            if (n <= 0)
                open = false;
            else
                (i == 0 ? r.out : r.err).append(buf, static_cast<std::size_t>(n));
        }
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    ::close(outFd);
    ::close(errFd);
    const bool timedOut = std::chrono::steady_clock::now() >= deadline;
    r.status = timedOut ? -1 : WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return r;
}

} // namespace

std::string programPath(const std::string &name)
{
    return std::string(RADAR_BINARY_DIR) + "/bin/" + name;
}

std::string scenePath(const std::string &name)
{
    return std::string(RADAR_SOURCE_DIR) + "/resources/scenes/" + name;
}

int ProgramResult::errLines() const
{
    return static_cast<int>(std::count(err.begin(), err.end(), '\n'));
}

ServerProcess::~ServerProcess()
{
    kill();
}

bool ServerProcess::start(const std::vector<std::string> &args)
{
    int out[2];
    if (::pipe(out) != 0)
        return false;
    const int null = ::open("/dev/null", O_RDWR);
    std::vector<std::string> all = {"--listen", "127.0.0.1:0", "--quiet"};
    all.insert(all.end(), args.begin(), args.end());
    m_pid = spawn(programPath("lambda-radard"), all, null, out[1], null);
    ::close(out[1]);
    ::close(null);
    std::string line;
    char c = 0;
    pollfd p{out[0], POLLIN, 0};
    while (::poll(&p, 1, 20000) == 1 && ::read(out[0], &c, 1) == 1 && c != '\n')
        line += c;
    ::close(out[0]);
    const std::string prefix = "listening on ";
    if (line.rfind(prefix, 0) != 0)
        return false;
    m_address = line.substr(prefix.size());
    return true;
}

void ServerProcess::kill()
{
    if (m_pid <= 0)
        return;
    ::kill(m_pid, SIGKILL);
    int status = 0;
    ::waitpid(m_pid, &status, 0);
    m_pid = -1;
}

ProgramResult runProgram(const std::string &program, const std::vector<std::string> &args, const std::string &input,
                         double timeoutS)
{
    int in[2], out[2], err[2];
    if (::pipe(in) != 0 || ::pipe(out) != 0 || ::pipe(err) != 0)
        return {};
    const pid_t pid = spawn(programPath(program), args, in[0], out[1], err[1]);
    ::close(in[0]);
    ::close(out[1]);
    ::close(err[1]);
    // Small inputs only (a few lines for hand steps): they fit the pipe, so this cannot block.
    if (!input.empty())
        [[maybe_unused]] auto n = ::write(in[1], input.data(), input.size());
    ::close(in[1]);
    return collect(pid, out[0], err[0], timeoutS);
}

bool BackgroundProgram::start(const std::string &program, const std::vector<std::string> &args)
{
    int out[2], err[2];
    if (::pipe(out) != 0 || ::pipe(err) != 0)
        return false;
    const int null = ::open("/dev/null", O_RDONLY);
    m_pid = spawn(programPath(program), args, null, out[1], err[1]);
    ::close(null);
    ::close(out[1]);
    ::close(err[1]);
    m_out = out[0];
    m_err = err[0];
    return m_pid > 0;
}

ProgramResult BackgroundProgram::finish(double timeoutS)
{
    ProgramResult r = collect(m_pid, m_out, m_err, timeoutS);
    m_pid = -1;
    return r;
}

void BackgroundProgram::signal(int sig)
{
    if (m_pid > 0)
        ::kill(m_pid, sig);
}

BackgroundProgram::~BackgroundProgram()
{
    if (m_pid > 0) {
        ::kill(m_pid, SIGKILL);
        int status = 0;
        ::waitpid(m_pid, &status, 0);
        ::close(m_out);
        ::close(m_err);
    }
}

std::string readFile(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace radar::test
