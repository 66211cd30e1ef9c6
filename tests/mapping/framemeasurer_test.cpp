// FrameMeasurer (radar-map's and the live map's frame -> measurement) through core's
// SpectrumPipeline, and with a range calibration on the calibrated axis.
#include "framemeasurer.h"

#include "ifprocessor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace radar;

namespace {

Frame posedFrame(FrameKind kind, std::uint32_t configId)
{
    Frame f;
    f.kind = kind;
    f.configId = configId;
    f.pose = {1.0f, 2.0f, 0.5f, 30.0f};
    f.sweeperDeg = 5.0f;
    f.panDeg = -2.0f;
    return f;
}

std::size_t peak(const std::vector<float> &db)
{
    return static_cast<std::size_t>(std::max_element(db.begin() + 1, db.end()) - db.begin());
}

} // namespace

TEST(FrameMeasurer, IfFramesAsTheProcessorMakesThemPoseFromTheHeader)
{
    const RadarConfig config;
    mapapp::FrameMeasurer measurer(true);
    measurer.setConfiguration(4, config);
    ASSERT_TRUE(measurer.knows(4));
    Frame f = posedFrame(FrameKind::If, 4);
    f.ifCodes.assign(static_cast<std::size_t>(config.adc.samples), 0);
    for (std::size_t i = 0; i < f.ifCodes.size(); ++i)
        f.ifCodes[i] = static_cast<std::int16_t>(800 * std::sin(0.3 * static_cast<double>(i)));
    mapping::Measurement m;
    ASSERT_EQ(measurer.measure(f, m), mapapp::FrameMeasurer::Result::Ok);
    EXPECT_EQ(m.db, IfProcessor(config).process(f.ifCodes).db);
    EXPECT_DOUBLE_EQ(m.binM, derive(config).binM);
    EXPECT_DOUBLE_EQ(m.pose.headingDeg, 33.0);
    EXPECT_DOUBLE_EQ(m.pose.z, 0.5);
    Frame unknown = f;
    unknown.configId = 9;
    EXPECT_EQ(measurer.measure(unknown, m), mapapp::FrameMeasurer::Result::UnknownConfig);
    Frame poseless = f;
    poseless.pose = {};
    EXPECT_EQ(measurer.measure(poseless, m), mapapp::FrameMeasurer::Result::NoPose);
    // An invalid configuration is refused with the id named, and stays unknown.
    RadarConfig bad;
    bad.adc.samples = 3;
    std::string error;
    EXPECT_FALSE(measurer.setConfiguration(5, bad, 0, error));
    EXPECT_NE(error.find("config_id 5"), std::string::npos) << error;
    EXPECT_FALSE(measurer.knows(5));
}

TEST(FrameMeasurer, ACalibrationPutsAnEchoAtItsTrueRange)
{
    // A spectrum frame (recorded bin 0.05 m) with an echo measured at 4.0 m: with scale 1.02 and
    // offset 0.05 m it is (4.0 - 0.05) / 1.02 = 3.873 m away.
    const RadarConfig config;
    mapapp::FrameMeasurer measurer(true);
    measurer.setConfiguration(1, config, 0.05);
    Frame f = posedFrame(FrameKind::Spectrum, 1);
    f.spectrumDb.assign(200, -90.0f);
    f.spectrumDb[80] = -10.0f;
    mapping::Measurement m;
    ASSERT_EQ(measurer.measure(f, m), mapapp::FrameMeasurer::Result::Ok);
    EXPECT_DOUBLE_EQ(m.binM, 0.05) << "the recorded bin size";
    EXPECT_NEAR(static_cast<double>(peak(m.db)) * m.binM, 4.0, 1e-12);
    RangeCalibration c;
    c.scale = 1.02;
    c.offsetM = 0.05;
    measurer.setRangeCalibration(c);
    ASSERT_EQ(measurer.measure(f, m), mapapp::FrameMeasurer::Result::Ok);
    EXPECT_DOUBLE_EQ(m.binM, 0.05 / 1.02);
    EXPECT_NEAR(static_cast<double>(peak(m.db)) * m.binM, (4.0 - 0.05) / 1.02, m.binM);
    measurer.setRangeCalibration(std::nullopt);
    ASSERT_EQ(measurer.measure(f, m), mapapp::FrameMeasurer::Result::Ok);
    EXPECT_EQ(m.db, f.spectrumDb);
}
