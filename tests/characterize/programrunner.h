#pragma once
// Runs the project's programs for the end-to-end tests: lambda-radard in the background (its
// "listening on" line read, killed at the end) and radar-characterize to its end with a given
// stdin, its exit status and stderr captured.

#include <string>
#include <sys/types.h>
#include <vector>

namespace radar::test {

std::string programPath(const std::string &name); // build/bin/<name>
std::string scenePath(const std::string &name);   // resources/scenes/<name>

class ServerProcess {
public:
    ServerProcess() = default;
    ~ServerProcess();
    ServerProcess(const ServerProcess &) = delete;
    ServerProcess &operator=(const ServerProcess &) = delete;
    // lambda-radard --listen 127.0.0.1:0 plus `args`; false when it did not start listening.
    bool start(const std::vector<std::string> &args);
    const std::string &address() const { return m_address; }
    void kill();

private:
    pid_t m_pid = -1;
    std::string m_address;
};

struct ProgramResult {
    int status = -1;       // exit status, 128 + signal when killed
    std::string out, err;
    int errLines() const;
};

// Runs build/bin/<program> with args, `input` as its stdin (then end of input); gives up and
// kills it after timeoutS seconds (status -1).
ProgramResult runProgram(const std::string &program, const std::vector<std::string> &args,
                         const std::string &input = {}, double timeoutS = 240);

// Starts radar-characterize and returns at once; finish() waits for it.
class BackgroundProgram {
public:
    bool start(const std::string &program, const std::vector<std::string> &args);
    ProgramResult finish(double timeoutS = 240);
    void signal(int sig);
    ~BackgroundProgram();

private:
    pid_t m_pid = -1;
    int m_out = -1, m_err = -1;
};

std::string readFile(const std::string &path);

} // namespace radar::test
