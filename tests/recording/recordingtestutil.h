#pragma once
// Shared helpers of the recording tests: a scratch directory per test, frames whose every value
// follows from their seq (so any reader can check them without stored copies), and the default
// configuration's JSON as core writes it.

#include "configjson.h"
#include "derivedparams.h"
#include "frame.h"
#include "radarconfig.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace radar::recording::test {

class ScratchDir {
public:
    ScratchDir()
    {
        const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
        m_path = std::filesystem::temp_directory_path() /
                 ("radar-rec-" + std::to_string(::getpid()) + "-" + std::string(info->test_suite_name()) + "-" +
                  info->name());
        std::filesystem::remove_all(m_path);
        std::filesystem::create_directories(m_path);
    }
    ~ScratchDir() { std::filesystem::remove_all(m_path); }
    std::string file(const std::string &name) const { return (m_path / name).string(); }

private:
    std::filesystem::path m_path;
};

inline std::int16_t codeOf(std::uint64_t seq, std::size_t i)
{
    // 12-bit signed codes, different for every frame and sample.
    return static_cast<std::int16_t>(static_cast<int>((seq * 131 + i * 17) % 4096) - 2048);
}

inline Frame makeIfFrame(std::uint64_t seq, std::uint32_t configId = 1, std::size_t samples = 288)
{
    Frame f;
    f.seq = seq;
    f.tNs = 1'700'000'000'000'000'000ULL + seq * 1'000'000ULL; // 1 ms apart
    f.kind = FrameKind::If;
    f.configId = configId;
    f.sweeperDeg = static_cast<float>(seq % 7) - 3.0f;
    f.panDeg = 1.5f;
    f.tiltDeg = -0.5f;
    f.pose = {static_cast<float>(seq) * 0.01f, 2.0f, 1.3f, 90.0f};
    f.ifCodes.resize(samples);
    for (std::size_t i = 0; i < samples; ++i)
        f.ifCodes[i] = codeOf(seq, i);
    return f;
}

inline Frame makeSpectrumFrame(std::uint64_t seq, std::uint32_t configId = 1, std::size_t bins = 145)
{
    Frame f = makeIfFrame(seq, configId, 0);
    f.kind = FrameKind::Spectrum;
    f.pose = {}; // unknown pose: NaN survives the round trip
    f.spectrumDb.resize(bins);
    for (std::size_t i = 0; i < bins; ++i)
        f.spectrumDb[i] = -80.0f + static_cast<float>((seq + i) % 60) * 0.5f;
    return f;
}

inline std::string configJson(const RadarConfig &config, std::uint32_t configId)
{
    return toJson(config, configId).dump();
}

inline std::string derivedJson(const RadarConfig &config) { return toJson(derive(config)).dump(); }

inline bool sameFloat(float a, float b) { return a == b || (std::isnan(a) && std::isnan(b)); }

inline void expectSameFrame(const Frame &a, const Frame &b)
{
    EXPECT_EQ(a.seq, b.seq);
    EXPECT_EQ(a.tNs, b.tNs);
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.configId, b.configId);
    EXPECT_TRUE(sameFloat(a.sweeperDeg, b.sweeperDeg));
    EXPECT_TRUE(sameFloat(a.panDeg, b.panDeg));
    EXPECT_TRUE(sameFloat(a.tiltDeg, b.tiltDeg));
    EXPECT_TRUE(sameFloat(a.pose.x, b.pose.x)) << a.pose.x << " vs " << b.pose.x;
    EXPECT_TRUE(sameFloat(a.pose.y, b.pose.y));
    EXPECT_TRUE(sameFloat(a.pose.z, b.pose.z));
    EXPECT_TRUE(sameFloat(a.pose.headingDeg, b.pose.headingDeg));
    EXPECT_EQ(a.ifCodes, b.ifCodes);
    EXPECT_EQ(a.spectrumDb, b.spectrumDb);
}

} // namespace radar::recording::test
