// The mapping engine's texts under a Czech locale (decimal comma), as in the workbench, which
// writes maps from inside QApplication: the ROS map YAML and the messages keep a decimal point.
#include "mapper.h"
#include "measurement.h"
#include "mapwriter.h"

#include "../core/localeguard.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

using namespace radar::mapping;

TEST(MappingLocale, RosMapYamlUsesADecimalPoint)
{
    radar::test::CzechLocale czech;
    ASSERT_TRUE(czech.active()) << "cs_CZ.UTF-8 is not installed (scripts/install-deps.sh generates it)";
    MapSnapshot s;
    s.resolution = 0.05;
    s.originX = -30;
    s.originY = 41;
    s.width = 2;
    s.height = 1;
    s.occupancy = {0.9f, 0.1f};
    s.directions = {1, 1};
    const std::string prefix = std::string(RADAR_BINARY_DIR) + "/mapping-locale-test";
    std::string error;
    ASSERT_TRUE(writeRosMap(s, prefix, error)) << error;
    std::ifstream f(prefix + ".yaml");
    std::stringstream yaml;
    yaml << f.rdbuf();
    EXPECT_NE(yaml.str().find("resolution: 0.050000\n"), std::string::npos) << yaml.str();
    EXPECT_NE(yaml.str().find("origin: [-1.500000, 2.050000, 0.0]\n"), std::string::npos) << yaml.str();
    for (const char *ext : {".yaml", ".pgm"})
        std::remove((prefix + ext).c_str());
}

TEST(MappingLocale, MeasurementMessagesUseADecimalPoint)
{
    radar::test::CzechLocale czech;
    ASSERT_TRUE(czech.active());
    radar::Frame frame;
    frame.kind = radar::FrameKind::Spectrum;
    frame.pose.x = frame.pose.y = frame.pose.headingDeg = 0.0f;
    frame.spectrumDb = {-50.0f, -40.0f};
    std::string error;
    EXPECT_FALSE(measurementFromFrame(frame, -0.5, error));
    EXPECT_NE(error.find("bin size -0.5 m"), std::string::npos) << error;
}
