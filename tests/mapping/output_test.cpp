// Map output: ROS map_server YAML + trinary PGM (cli.md) and the colour PNG.

#include "mapwriter.h"
#include "synthetic.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <fstream>
#include <sstream>

using namespace radar::mapping;
using namespace radar::mapping::test;

namespace {

// 3 x 2 cells at 0.5 m with its lower-left corner at world (-1.5, 2.0).
MapSnapshot tiny()
{
    MapSnapshot s;
    s.resolution = 0.5;
    s.originX = -3;
    s.originY = 4;
    s.width = 3;
    s.height = 2;
    s.occupancy = {0.9f, 0.1f, 0.5f,   // row 0 (south)
                   0.66f, 0.19f, 0.3f}; // row 1 (north)
    s.directions = {1, 1, 1, 1, 1, 0};
    s.occupancy[5] = 0.1f; // never observed: unknown whatever p says
    return s;
}

std::string slurp(const std::string &path)
{
    std::ifstream f(path, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

} // namespace

TEST(RosMap, TrinaryValuesAndThresholds)
{
    EXPECT_EQ(trinary(0.651f, true), 0);
    EXPECT_EQ(trinary(0.65f, true), 205);
    EXPECT_EQ(trinary(0.5f, true), 205);
    EXPECT_EQ(trinary(0.196f, true), 205);
    EXPECT_EQ(trinary(0.195f, true), 254);
    EXPECT_EQ(trinary(0.01f, false), 205);
}

TEST(RosMap, PgmIsNorthUpP5)
{
    const std::vector<std::uint8_t> pgm = encodePgm(tiny());
    const std::string header = "P5\n3 2\n255\n";
    ASSERT_EQ(pgm.size(), header.size() + 6);
    EXPECT_EQ(std::string(pgm.begin(), pgm.begin() + header.size()), header);
    const std::uint8_t *px = pgm.data() + header.size();
    // First image row is the northern map row.
    EXPECT_EQ(px[0], 0);
    EXPECT_EQ(px[1], 254);
    EXPECT_EQ(px[2], 205);
    EXPECT_EQ(px[3], 0);
    EXPECT_EQ(px[4], 254);
    EXPECT_EQ(px[5], 205);
}

TEST(RosMap, YamlHasOriginOfTheLowerLeftPixel)
{
    const std::string prefix = std::string(RADAR_BINARY_DIR) + "/mapping-output-test";
    std::string error;
    ASSERT_TRUE(writeRosMap(tiny(), prefix, error)) << error;
    const std::string yaml = slurp(prefix + ".yaml");
    EXPECT_NE(yaml.find("image: mapping-output-test.pgm\n"), std::string::npos) << yaml;
    EXPECT_NE(yaml.find("resolution: 0.500000\n"), std::string::npos) << yaml;
    EXPECT_NE(yaml.find("origin: [-1.500000, 2.000000, 0.0]\n"), std::string::npos) << yaml;
    EXPECT_NE(yaml.find("occupied_thresh: 0.65\n"), std::string::npos);
    EXPECT_NE(yaml.find("free_thresh: 0.196\n"), std::string::npos);
    EXPECT_NE(yaml.find("negate: 0\n"), std::string::npos);
    EXPECT_NE(yaml.find("mode: trinary\n"), std::string::npos);
    const std::string pgm = slurp(prefix + ".pgm");
    const std::vector<std::uint8_t> expected = encodePgm(tiny());
    EXPECT_EQ(pgm, std::string(expected.begin(), expected.end()));
    EXPECT_FALSE(writeRosMap(tiny(), "/nonexistent-dir/map", error));
    EXPECT_NE(error.find("/nonexistent-dir/map.pgm"), std::string::npos);
}

TEST(RosMap, MappedWallLandsAtItsWorldPositionInThePgm)
{
    GroundTruth truth = {wall(5.0, -3.0, 5.0, 3.0)};
    IdealProfiler prof(truth, {});
    auto mapper = makeMapper(Algorithm::Radar, MappingParams{});
    mapDrive(*mapper, prof, straightDrive(0, -1, 0, 1, 0.0, 40));
    const MapSnapshot s = mapper->snapshot();
    const std::vector<std::uint8_t> pgm = encodePgm(s);
    const std::size_t header = pgm.size() - s.cells();
    // Pixel (column, image row) of world (x, y) as map_server computes it from origin.
    auto pixel = [&](double x, double y) {
        const int col = int(std::floor((x - s.originXm()) / s.resolution));
        const int rowFromBottom = int(std::floor((y - s.originYm()) / s.resolution));
        return pgm[header + std::size_t(s.height - 1 - rowFromBottom) * s.width + col];
    };
    EXPECT_EQ(pixel(5.02, 0.01), 0);
    EXPECT_EQ(pixel(9.0, 0.0), 205); // behind the wall: unknown
}

TEST(ColourImage, PngDecodesToTheRenderedPixels)
{
    MapSnapshot s = tiny();
    s.trajectory = {{-1.4, 2.1, 0, 0}, {-0.1, 2.9, 0, 0}};
    ImageOptions o;
    o.scale = 4;
    const RgbImage img = renderImage(s, o);
    EXPECT_EQ(img.width, 12);
    EXPECT_EQ(img.height, 8);
    const std::vector<std::uint8_t> png = encodePng(img);
    ASSERT_GT(png.size(), 33u);
    EXPECT_EQ(std::string(png.begin() + 1, png.begin() + 4), "PNG");
    EXPECT_EQ(std::string(png.begin() + 12, png.begin() + 16), "IHDR");
    const std::size_t idatLen = (std::size_t(png[33]) << 24) | (png[34] << 16) | (png[35] << 8) | png[36];
    ASSERT_EQ(std::string(png.begin() + 37, png.begin() + 41), "IDAT");
    std::vector<std::uint8_t> raw((12 * 3 + 1) * 8);
    uLongf size = raw.size();
    ASSERT_EQ(uncompress(raw.data(), &size, png.data() + 41, idatLen), Z_OK);
    ASSERT_EQ(size, raw.size());
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 36; ++x)
            ASSERT_EQ(raw[y * 37 + 1 + x], img.rgb[y * 36 + x]);
    // The trajectory is drawn blue from pixel (0, 7) (world -1.4, 2.1).
    EXPECT_EQ(img.rgb[(7 * 12 + 0) * 3 + 2], 220);
    // Unknown grey in the never-observed north-east cell; an occupied cell is darker than a free one.
    o.trajectory = false;
    const RgbImage plain = renderImage(s, o);
    EXPECT_EQ(plain.rgb[(0 * 12 + 11) * 3], 150);
    EXPECT_LT(plain.rgb[(7 * 12 + 0) * 3], plain.rgb[(7 * 12 + 4) * 3]);
}
