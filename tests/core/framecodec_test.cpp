// The RLF1 frame block of protocol.md: layout at the documented offsets, round trip, errors.
#include "framecodec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

using namespace radar;

namespace {

Frame sampleFrame()
{
    Frame f;
    f.seq = 0x0102030405060708ull;
    f.tNs = 1765000000123456789ull;
    f.kind = FrameKind::If;
    f.configId = 42;
    f.sweeperDeg = 12.5f;
    f.panDeg = -3.0f;
    f.tiltDeg = 1.5f;
    f.pose = {1.0f, 2.0f, 0.5f, 90.0f};
    f.ifCodes = {0, 1, -1, 2047, -2048};
    return f;
}

template <typename T>
T at(const std::vector<std::uint8_t> &b, std::size_t offset)
{
    T v;
    std::memcpy(&v, b.data() + offset, sizeof v);
    return v;
}

} // namespace

TEST(FrameCodec, FieldsSitAtTheProtocolOffsets)
{
    const auto bytes = encodeFrame(sampleFrame());
    ASSERT_EQ(bytes.size(), 64u + 5 * 2);
    EXPECT_EQ(std::memcmp(bytes.data(), "RLF1", 4), 0);
    EXPECT_EQ(at<std::uint32_t>(bytes, 4), 64u);
    EXPECT_EQ(at<std::uint64_t>(bytes, 8), 0x0102030405060708ull);
    EXPECT_EQ(bytes[8], 0x08); // little-endian
    EXPECT_EQ(at<std::uint64_t>(bytes, 16), 1765000000123456789ull);
    EXPECT_EQ(at<std::uint32_t>(bytes, 24), 0u);
    EXPECT_EQ(at<std::uint32_t>(bytes, 28), 5u);
    EXPECT_EQ(at<std::uint32_t>(bytes, 32), 42u);
    EXPECT_EQ(at<float>(bytes, 36), 12.5f);
    EXPECT_EQ(at<float>(bytes, 40), -3.0f);
    EXPECT_EQ(at<float>(bytes, 44), 1.5f);
    EXPECT_EQ(at<float>(bytes, 60), 90.0f);
    EXPECT_EQ(at<std::int16_t>(bytes, 64 + 3 * 2), 2047);
}

TEST(FrameCodec, RoundTripIfAndSpectrum)
{
    Frame f = sampleFrame();
    Frame back;
    std::string error;
    ASSERT_TRUE(decodeFrame(encodeFrame(f), back, error)) << error;
    EXPECT_EQ(back.seq, f.seq);
    EXPECT_EQ(back.ifCodes, f.ifCodes);
    EXPECT_EQ(back.pose.headingDeg, 90.0f);
    f.kind = FrameKind::Spectrum;
    f.ifCodes.clear();
    f.spectrumDb = {-80.0f, -12.25f, 0.0f};
    f.pose = Pose{};
    ASSERT_TRUE(decodeFrame(encodeFrame(f), back, error)) << error;
    EXPECT_EQ(back.kind, FrameKind::Spectrum);
    EXPECT_EQ(back.spectrumDb, f.spectrumDb);
    EXPECT_TRUE(std::isnan(back.pose.x));
    EXPECT_FALSE(back.pose.known());
}

TEST(FrameCodec, LargerHeaderIsSkipped)
{
    auto bytes = encodeFrame(sampleFrame());
    bytes.insert(bytes.begin() + 64, 16, 0xAB);
    const std::uint32_t size = 80;
    std::memcpy(bytes.data() + 4, &size, 4);
    Frame back;
    std::string error;
    ASSERT_TRUE(decodeFrame(bytes, back, error)) << error;
    EXPECT_EQ(back.ifCodes, sampleFrame().ifCodes);
}

TEST(FrameCodec, MalformedFramesAreRefusedWithAReason)
{
    const auto good = encodeFrame(sampleFrame());
    Frame back;
    back.seq = 7;
    std::string error;
    EXPECT_FALSE(decodeFrame(std::span(good).first(40), back, error));
    EXPECT_NE(error.find("shorter than the 64-byte header"), std::string::npos);
    auto bad = good;
    bad[0] = 'X';
    EXPECT_FALSE(decodeFrame(bad, back, error));
    EXPECT_NE(error.find("magic"), std::string::npos);
    bad = good;
    bad[24] = 7;
    EXPECT_FALSE(decodeFrame(bad, back, error));
    EXPECT_NE(error.find("kind 7 is unknown"), std::string::npos);
    bad = good;
    bad.pop_back();
    EXPECT_FALSE(decodeFrame(bad, back, error));
    EXPECT_NE(error.find("does not match"), std::string::npos);
    EXPECT_EQ(back.seq, 7u); // untouched
}
