// radar-map end to end (cli.md): a simulated scene drive to YAML + PGM + PNG, and the exit
// codes of bad usage and runtime failures.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <sys/wait.h>

namespace {

struct Result {
    int status = -1;
    std::string out;
};

Result run(const std::string &args)
{
    const std::string cmd = std::string(RADAR_BINARY_DIR) + "/bin/radar-map " + args + " 2>/dev/null";
    Result r;
    FILE *p = popen(cmd.c_str(), "r");
    if (!p)
        return r;
    std::array<char, 4096> buf{};
    while (fgets(buf.data(), buf.size(), p))
        r.out += buf.data();
    const int st = pclose(p);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return r;
}

std::string slurp(const std::string &path)
{
    std::ifstream f(path, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

} // namespace

TEST(RadarMap, SceneDriveWritesTheRosPairAndPng)
{
    const std::string prefix = std::string(RADAR_BINARY_DIR) + "/radar-map-test";
    const Result r = run("--scene " + std::string(RADAR_SHARED_DIR) + "/scenes/entrance-hall.json --out " + prefix
                         + " --resolution 0.1 --rate 5 --algorithm logodds");
    ASSERT_EQ(r.status, 0) << r.out;
    std::smatch m;
    const std::regex last(R"(measurements=(\d+) cells=(\d+)\*(\d+) seconds=[0-9.]+\n$)");
    ASSERT_TRUE(std::regex_search(r.out, m, last)) << r.out;
    EXPECT_EQ(std::stoi(m[1]), 58 * 5 + 1); // 58 s drive at 5 Hz, both ends
    const std::string header = "P5\n" + m[2].str() + " " + m[3].str() + "\n255\n";
    const std::string pgm = slurp(prefix + ".pgm");
    ASSERT_EQ(pgm.substr(0, header.size()), header);
    EXPECT_EQ(pgm.size(), header.size() + std::stoul(m[2]) * std::stoul(m[3]));
    for (std::size_t i = header.size(); i < pgm.size(); ++i) {
        const auto v = static_cast<unsigned char>(pgm[i]);
        ASSERT_TRUE(v == 0 || v == 254 || v == 205) << int(v);
    }
    const std::string yaml = slurp(prefix + ".yaml");
    EXPECT_NE(yaml.find("image: radar-map-test.pgm"), std::string::npos);
    EXPECT_NE(yaml.find("resolution: 0.100000"), std::string::npos);
    EXPECT_EQ(slurp(prefix + ".png").substr(1, 3), "PNG");
}

TEST(RadarMap, ExitCodes)
{
    EXPECT_EQ(run("--help").status, 0);
    EXPECT_EQ(run("--version").status, 0);
    EXPECT_EQ(run("").status, 2);
    EXPECT_EQ(run("--scene a.json").status, 2);                      // no --out
    EXPECT_EQ(run("--scene a.json --recording b --out c").status, 2); // both inputs
    EXPECT_EQ(run("--scene a.json --out c --resolution -1").status, 2);
    EXPECT_EQ(run("--scene a.json --out c --algorithm octomap").status, 2);
    EXPECT_EQ(run("--frobnicate").status, 2);
    EXPECT_EQ(run("--scene /nonexistent/scene.json --out /tmp/x").status, 1);
    EXPECT_EQ(run("--recording /nonexistent/rec.sqlite --out /tmp/x").status, 1);
    EXPECT_EQ(run("--scene " + std::string(RADAR_SHARED_DIR) + "/scenes/entrance-hall.json --out /nonexistent/dir/x").status, 1);
    EXPECT_EQ(run("--scene " + std::string(RADAR_SHARED_DIR) + "/scenes/lab-reflector.json --out /tmp/x").status, 1);
}
