// The error image of radar-map --evaluate-image: each cell's colour says what the evaluation
// counted it as, so a user can see where precision and recall were lost.

#include "mapquality.h"
#include "qualityimage.h"
#include "synthetic.h"

#include <gtest/gtest.h>

using namespace radar::mapping;
using namespace radar::mapping::test;

namespace {

// 6 m x 4 m, 0.1 m cells, seen everywhere and not occupied: x from 0 to 6 m, y from -2 to 2 m.
MapSnapshot freeMap()
{
    return seenMap(0.1, 0, -20, 60, 40, 0.3f);
}

bool pixelIs(const RgbImage &img, int x, int y, const std::uint8_t c[3])
{
    const std::uint8_t *p = &img.rgb[(static_cast<std::size_t>(y) * img.width + x) * 3];
    return p[0] == c[0] && p[1] == c[1] && p[2] == c[2];
}

int count(const RgbImage &img, const std::uint8_t c[3])
{
    int n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            n += pixelIs(img, x, y, c);
    return n;
}

} // namespace

TEST(QualityImage, TrueFalseAndMissedShowInTheirColours)
{
    // The wall x = 2, -1 < y < 1, seen from the origin: the map holds its upper half only and
    // one false cell at (4.05, 1.05).
    const GroundTruth truth = {wall(2.0, -1.0, 2.0, 1.0)};
    MapSnapshot s = freeMap();
    for (int row = 0; row < s.height; ++row)
        if (s.cellCentreY(row) > 0 && s.cellCentreY(row) < 1)
            s.occupancy[s.index(20, row)] = 0.9f;
    s.occupancy[s.index(40, 30)] = 0.9f;
    const std::vector<SensorPose> drive = {{0.0, 0.0, 1.0, 0.0}, {0.0, 0.0, 1.0, 20.0}, {0.0, 0.0, 1.0, -20.0}};
    const MapQuality q = evaluateMap(s, truth, drive);
    ASSERT_GT(q.missedPoints.size(), 0u);
    EXPECT_EQ(static_cast<int>(q.missedPoints.size()), q.seeableSamples - q.recalledSamples);
    for (const auto &[x, y] : q.missedPoints)
        EXPECT_LT(y, -0.2) << "a point within 0.3 m of a mapped cell is recalled";

    const RgbImage img = qualityImage(s, truth, q, QualityOptions{}, 2);
    // The crop keeps the truth and the occupied cells with a metre around: columns 10-50 (x 1 to
    // 5.1 m) and every row (y -2 to 2 m, the map's own edge).
    EXPECT_EQ(img.width, 41 * 2);
    EXPECT_EQ(img.height, 40 * 2);
    // Pixel of world (x, y): column (x / 0.1 - 10) * 2, row (top = north) (19 - (y / 0.1 + 20)) * 2.
    auto at = [&](double x, double y, const std::uint8_t c[3]) {
        const int col = (static_cast<int>(std::floor(x / 0.1)) - 10) * 2;
        const int row = (39 - (static_cast<int>(std::floor(y / 0.1)) + 20)) * 2;
        return pixelIs(img, col, row, c);
    };
    EXPECT_TRUE(at(2.05, 0.55, kTrueCell));
    EXPECT_TRUE(at(4.05, 1.05, kFalseCell));
    EXPECT_EQ(count(img, kFalseCell), 4); // one cell, 2 x 2 pixels
    EXPECT_TRUE(at(q.missedPoints.front()[0], q.missedPoints.front()[1], kMissedPoint));
    EXPECT_TRUE(at(2.05, -0.55, kMissedPoint));
    EXPECT_TRUE(at(2.05, 1.05, kTruthLine)); // the wall's end, neither mapped nor missed
    EXPECT_TRUE(at(3.05, 0.05, kSeenCell));
}

TEST(QualityImage, AReflectorCellIsTrueAndAnEmptyTruthKeepsTheWholeMap)
{
    MapSnapshot s = freeMap();
    s.occupancy[s.index(30, 20)] = 0.9f; // (3.05, 0.05)
    QualityOptions o;
    o.pointTargets = {{3.0, 0.0}};
    s.directions[s.index(25, 25)] = 0; // never seen
    const MapQuality q = evaluateMap(s, {}, {{0.0, 0.0, 1.0, 0.0}}, o);
    const RgbImage img = qualityImage(s, {}, q, o, 1);
    EXPECT_EQ(count(img, kTrueCell), 1);
    EXPECT_EQ(count(img, kFalseCell), 0);
    // Without truth the crop is the occupied cell and its metre: 21 x 21 cells.
    EXPECT_EQ(img.width, 21);
    EXPECT_EQ(img.height, 21);
    EXPECT_TRUE(pixelIs(img, 25 - 20, 20 - (25 - 10), kUnseenCell));
}
