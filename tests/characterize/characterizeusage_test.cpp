// radar-characterize's command line (cli.md): --help, --version, and bad usage of every kind
// exits 2 with one sentence naming the option, before anything is measured.
#include "programrunner.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

using radar::test::runProgram;

namespace {

struct BadCase {
    std::vector<std::string> args;
    std::string named; // what the sentence must name
};

} // namespace

TEST(CharacterizeUsage, HelpAndVersion)
{
    auto help = runProgram("radar-characterize", {"--help"});
    EXPECT_EQ(help.status, 0);
    EXPECT_NE(help.out.find("radar-characterize beam|range|materials|visibility"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("--per-node N [10]"), std::string::npos) << help.out;
    auto version = runProgram("radar-characterize", {"--version"});
    EXPECT_EQ(version.status, 0);
    EXPECT_EQ(version.out.rfind("radar-characterize ", 0), 0u) << version.out;
}

TEST(CharacterizeUsage, BadUsageExits2WithOneSentenceNamingTheOption)
{
    const std::vector<std::string> c = {"--connect", "127.0.0.1:1", "--out", "/tmp/never.json"};
    auto with = [&c](std::vector<std::string> a) {
        a.insert(a.begin() + 1, c.begin(), c.end());
        return a;
    };
    const std::vector<BadCase> cases = {
        {{}, "procedure"},
        {{"sweep"}, "unknown procedure 'sweep'"},
        {with({"beam", "--pan", "10:-10:0"}), "--pan"},
        {with({"beam", "--pan", "-10:10:0"}), "--pan"},
        {with({"beam", "--tilt", "a:b:c"}), "--tilt"},
        {with({"beam", "--per-node", "0"}), "--per-node"},
        {with({"beam", "--per-node", "-3"}), "--per-node"},
        {with({"beam", "--per-node", "2.5"}), "--per-node"},
        {with({"beam", "--target-distance", "3"}), "--target-distance is not an option of beam"},
        {with({"beam", "--bogus"}), "'--bogus'"},
        {with({"beam", "--pan"}), "--pan needs a value"},
        {with({"range"}), "--target-distance"},
        {with({"range", "--target-distance", "3", "--step", "0"}), "--step"},
        {with({"range", "--target-distance", "3", "--from", "5", "--to", "1"}), "--to"},
        {with({"range", "--target-distance", "-1"}), "--target-distance"},
        {with({"range", "--target-distance", "3", "--detector", "best"}), "--detector"},
        {with({"range", "--target-distance", "3", "--per-step", "0"}), "--per-step"},
        {with({"range", "--target-distance", "3", "--save-calibration"}), "--save-calibration needs a value"},
        {with({"beam", "--save-calibration", "cal.json"}), "--save-calibration is not an option of beam"},
        {with({"materials", "--samples", "glass,,brick"}), "--samples"},
        {with({"materials", "--samples", "air"}), "--samples"},
        {with({"materials", "--samples", "glass,glass"}), "--samples"},
        {with({"materials", "--samples", "glass", "--per-sample", "0"}), "--per-sample"},
        {with({"visibility", "--material", "brick", "--angles", "-95:95:1"}), "--angles"},
        {with({"visibility", "--material", "brick", "--distance", "0"}), "--distance"},
        {with({"visibility", "--material", "brick", "--per-angle", "x"}), "--per-angle"},
        {{"beam", "--out", "/tmp/never.json"}, "--connect"},
        {{"beam", "--connect", "nohost", "--out", "/tmp/never.json"}, "--connect"},
        {{"beam", "--connect", "127.0.0.1:1"}, "--out"},
        {with({"beam", "--config", "/nonexistent/config.json"}), "--config"},
        {{"analyse", "--out", "/tmp/never.json"}, "--recording"},
        {{"analyse", "--recording", "x.radrec", "--out", "/tmp/never.json", "--pan", "1"}, "--pan is not an option of analyse"},
    };
    for (const auto &bad : cases) {
        auto r = runProgram("radar-characterize", bad.args);
        const std::string what = bad.args.empty() ? std::string("(none)") : bad.args.back();
        EXPECT_EQ(r.status, 2) << what << ": " << r.err;
        EXPECT_EQ(r.errLines(), 1) << what << ": " << r.err;
        EXPECT_NE(r.err.find(bad.named), std::string::npos) << what << ": " << r.err;
        EXPECT_EQ(r.err.rfind("radar-characterize: ", 0), 0u) << r.err;
    }
    EXPECT_FALSE(std::filesystem::exists("/tmp/never.json"));
}

TEST(CharacterizeUsage, AnExistingRecordingIsNeverOverwritten)
{
    const auto dir = std::filesystem::temp_directory_path() / ("characterize-usage-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string taken = (dir / "taken.radrec").string();
    { std::ofstream(taken) << "precious"; }
    auto r = runProgram("radar-characterize", {"beam", "--connect", "127.0.0.1:1", "--out", (dir / "r.json").string(),
                                               "--recording", taken});
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("never overwritten"), std::string::npos) << r.err;
    EXPECT_EQ(radar::test::readFile(taken), "precious");
    std::filesystem::remove_all(dir);
}

TEST(CharacterizeUsage, NoServerIsARuntimeFailure)
{
    auto r = runProgram("radar-characterize", {"beam", "--connect", "127.0.0.1:1", "--out", "/tmp/never.json"});
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(r.errLines(), 1) << r.err;
    EXPECT_NE(r.err.find("127.0.0.1:1"), std::string::npos) << r.err;
}
