// What the installed server needs (packaging/): its default scene found beside the program in
// an installed tree, and --require-token-off-loopback, the service's refusal to listen where
// other machines can reach it without a token.
#include "installpaths.h"
#include "listenpolicy.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace radar::server;

namespace {

struct TempTree {
    fs::path root = fs::temp_directory_path() / ("radar-install-" + std::to_string(::getpid()));
    TempTree() { fs::create_directories(root / "bin"); }
    ~TempTree() { fs::remove_all(root); }
    void addInstalledScene()
    {
        fs::create_directories(root / "share/radar-workbench/scenes");
        std::ofstream(root / "share/radar-workbench/scenes/default.json") << "{}";
    }
};

// Runs lambda-radard with ARGS through the shell; returns its exit status and what it wrote.
int runServer(const std::string &args, std::string &output)
{
    const std::string command = std::string("'") + RADAR_BINARY_DIR + "/bin/lambda-radard' " + args + " 2>&1";
    FILE *p = popen(command.c_str(), "r");
    if (!p)
        return -1;
    char buf[512];
    while (std::fgets(buf, sizeof buf, p))
        output += buf;
    const int status = pclose(p);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace

TEST(InstallPaths, InstalledSceneBesideTheProgramWins)
{
    TempTree t;
    t.addInstalledScene();
    EXPECT_EQ(defaultScenePath((t.root / "bin").string(), "/src"),
              (t.root / "share/radar-workbench/scenes/default.json").string());
}

TEST(InstallPaths, SourceTreeSceneWithoutAnInstalledOne)
{
    TempTree t;
    EXPECT_EQ(defaultScenePath((t.root / "bin").string(), "/src"), "/src/resources/scenes/default.json");
    EXPECT_EQ(defaultScenePath((t.root / "bin").string(), ""), "");
    EXPECT_EQ(defaultScenePath("", "/src"), "/src/resources/scenes/default.json");
}

TEST(InstallPaths, ProgramDirIsTheRunningProgramsFolder)
{
    const fs::path exe = fs::read_symlink("/proc/self/exe");
    EXPECT_EQ(programDir(), exe.parent_path().string());
}

TEST(ListenPolicy, LoopbackAddresses)
{
    for (const char *host : {"127.0.0.1", "127.10.20.30", "::1", "::ffff:127.0.0.1", "localhost"})
        EXPECT_TRUE(isLoopbackHost(host)) << host;
    for (const char *host : {"0.0.0.0", "::", "", "192.0.2.7", "10.0.0.1", "2001:db8::1", "::ffff:192.0.2.7"})
        EXPECT_FALSE(isLoopbackHost(host)) << host;
}

TEST(ListenPolicy, OpenAddressNeedsAToken)
{
    const std::string refusal = openListenRefusal("0.0.0.0", 5025, "");
    EXPECT_NE(refusal.find("0.0.0.0:5025"), std::string::npos) << refusal;
    EXPECT_NE(refusal.find("--token-file"), std::string::npos) << refusal;
    EXPECT_NE(openListenRefusal("::", 5025, "").find("[::]:5025"), std::string::npos);
    EXPECT_EQ(openListenRefusal("0.0.0.0", 5025, "/etc/lambda-radard/token"), "");
    EXPECT_EQ(openListenRefusal("127.0.0.1", 5025, ""), "");
    EXPECT_EQ(openListenRefusal("::1", 5025, ""), "");
}

TEST(ListenPolicy, ServerRefusesAnOpenAddressWithoutATokenInOneLine)
{
    std::string out;
    EXPECT_EQ(runServer("--require-token-off-loopback --listen 0.0.0.0:0", out), 2);
    EXPECT_EQ(out.rfind("lambda-radard: refusing to listen on 0.0.0.0:0 without a token", 0), 0u) << out;
    EXPECT_EQ(out.find('\n'), out.size() - 1) << out; // exactly one line, for the journal
}

TEST(ListenPolicy, ServerWithTheOptionStillStartsOnLoopbackAndWithAToken)
{
    // A bad token file proves the check passed and the server went on to start (exit 1, not 2).
    std::string out;
    EXPECT_EQ(runServer("--require-token-off-loopback --listen 0.0.0.0:0 --token-file /nonexistent/token", out), 1) << out;
    EXPECT_NE(out.find("cannot read token file"), std::string::npos) << out;
    // Loopback without a token passes too: the missing recording stops it later, with exit 1.
    out.clear();
    EXPECT_EQ(runServer("--require-token-off-loopback --listen 127.0.0.1:0 --backend replay --recording /nonexistent/r.radrec", out), 1)
        << out;
    EXPECT_EQ(out.find("refusing"), std::string::npos) << out;
}
