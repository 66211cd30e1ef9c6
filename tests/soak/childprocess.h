#pragma once
// A program the soak runs beside itself (lambda-radard, radar-record): started with posix_spawn,
// its stdout read through a pipe, its stderr into a log file, its resident memory read from
// /proc. The destructor kills what is still running, so a failed test leaves no process behind.

#include <string>
#include <sys/types.h>
#include <vector>

namespace radar::soak {

class ChildProcess {
public:
    ChildProcess() = default;
    ~ChildProcess();
    ChildProcess(const ChildProcess &) = delete;
    ChildProcess &operator=(const ChildProcess &) = delete;

    // argv[0] is the program's path.
    bool start(const std::vector<std::string> &argv, const std::string &stderrLog, std::string &error);
    // One line of stdout (without LF); false on timeout or end of output.
    bool readLine(std::string &line, int timeoutMs);
    // True while the process has not exited (reaps it when it has).
    bool running();
    // VmRSS in KiB; -1 when the process is gone.
    long residentKib() const;
    // SIGTERM, then waits up to timeoutMs (SIGKILL after); the exit status or -1 if killed.
    int terminate(int timeoutMs);
    // Waits up to timeoutMs for the process to end by itself; the exit status, -1 on timeout.
    int wait(int timeoutMs);
    pid_t pid() const { return m_pid; }

private:
    pid_t m_pid = -1;
    int m_stdout = -1;
    int m_status = -1;
    bool m_exited = false;
    std::string m_buffer;
};

} // namespace radar::soak
