// lambda-radard as a program (cli.md): --help, --version, exit codes, the listening line and a
// clean exit on SIGINT/SIGTERM.
#include "syncclient.h"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

const std::string kProgram = std::string(RADAR_BINARY_DIR) + "/bin/lambda-radard";

struct Child {
    pid_t pid = -1;
    FILE *out = nullptr;
    int errFd = -1;
};

Child spawn(const std::vector<std::string> &args)
{
    int outPipe[2], errPipe[2];
    EXPECT_EQ(pipe(outPipe), 0);
    EXPECT_EQ(pipe(errPipe), 0);
    Child c;
    c.pid = fork();
    if (c.pid == 0) {
        dup2(outPipe[1], 1);
        dup2(errPipe[1], 2);
        close(outPipe[0]);
        close(errPipe[0]);
        std::vector<char *> argv;
        argv.push_back(const_cast<char *>(kProgram.c_str()));
        for (const auto &a : args)
            argv.push_back(const_cast<char *>(a.c_str()));
        argv.push_back(nullptr);
        execv(kProgram.c_str(), argv.data());
        _exit(127);
    }
    close(outPipe[1]);
    close(errPipe[1]);
    c.out = fdopen(outPipe[0], "r");
    c.errFd = errPipe[0];
    return c;
}

int finish(Child &c, std::string *err = nullptr)
{
    int status = 0;
    waitpid(c.pid, &status, 0);
    char buf[4096];
    ssize_t n;
    std::string e;
    while ((n = read(c.errFd, buf, sizeof buf)) > 0)
        e.append(buf, static_cast<std::size_t>(n));
    if (err)
        *err = e;
    fclose(c.out);
    close(c.errFd);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string readLine(FILE *f)
{
    char buf[512];
    if (!fgets(buf, sizeof buf, f))
        return {};
    return buf;
}

} // namespace

TEST(Program, HelpAndVersion)
{
    Child h = spawn({"--help"});
    std::string help = readLine(h.out);
    EXPECT_EQ(finish(h), 0);
    EXPECT_NE(help.find("usage: lambda-radard"), std::string::npos);
    Child v = spawn({"--version"});
    std::string version = readLine(v.out);
    EXPECT_EQ(finish(v), 0);
    EXPECT_EQ(version.rfind("lambda-radard ", 0), 0u) << version;
}

TEST(Program, BadUsageExits2WithOneSentence)
{
    for (auto args : std::vector<std::vector<std::string>>{{"--bogus"}, {"--backend", "quantum"}, {"--listen", "nohost"},
                                                           {"--listen", "127.0.0.1:99999"}, {"--listen"}}) {
        Child c = spawn(args);
        std::string err;
        EXPECT_EQ(finish(c, &err), 2) << args[0];
        EXPECT_NE(err.find("lambda-radard: "), std::string::npos) << err;
        EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    }
}

TEST(Program, RuntimeFailureExits1)
{
    Child c = spawn({"--backend", "sim", "--scene", "/nonexistent/scene.json", "--listen", "127.0.0.1:0"});
    std::string err;
    EXPECT_EQ(finish(c, &err), 1);
    EXPECT_NE(err.find("scene"), std::string::npos) << err;
    Child d = spawn({"--backend", "spidev", "--spi-device", "/dev/spidev-none.0", "--listen", "127.0.0.1:0"});
    EXPECT_EQ(finish(d, &err), 1);
    EXPECT_NE(err.find("spidev-none"), std::string::npos) << err;
}

TEST(Program, ListensAndStopsCleanlyOnSignals)
{
    for (int sig : {SIGTERM, SIGINT}) {
        Child c = spawn({"--backend", "fake", "--listen", "127.0.0.1:0", "--quiet"});
        std::string line = readLine(c.out);
        ASSERT_EQ(line.rfind("listening on 127.0.0.1:", 0), 0u) << line;
        std::string hostPort = line.substr(13, line.size() - 14);
        radar::client::SyncClient client;
        std::string error, answer;
        ASSERT_TRUE(client.connect(hostPort, 3000, error)) << error;
        ASSERT_TRUE(client.command("INIT:CONT ON", error)) << error;
        ASSERT_TRUE(client.query("*IDN?", answer, error)) << error;
        kill(c.pid, sig);
        EXPECT_EQ(finish(c), 0) << "signal " << sig;
    }
}
