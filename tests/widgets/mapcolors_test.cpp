// The view colours occupancy as radar-map's PNG does: same rule, to one level of rounding.

#include "mapcolors.h"
#include "mapfixture.h"
#include "mapviewmodel.h"
#include "mapwriter.h"
#include "snapshotsource.h"

#include <gtest/gtest.h>

#include <cstdlib>

using namespace radar;
using namespace radar::widgets;
using namespace radar::widgets::test;

TEST(MapColors, OccupancyTableAgreesWithThePngWriterForEveryCell)
{
    // 4096 cells from p = 0 to 1, with the values just either side of 1/2 where the PNG's
    // darkening is steepest; every other cell never scanned.
    mapping::MapSnapshot s = blankSnapshot(0, 0, 64, 64);
    for (int i = 0; i < 4096; ++i) {
        float p = i / 4095.0f;
        if (i % 97 == 1)
            p = 0.5f + 1e-4f * (i % 7);
        s.occupancy[std::size_t(i)] = p;
        s.directions[std::size_t(i)] = (i % 11 == 0) ? 0 : 3;
    }
    const mapping::RgbImage png = mapping::renderImage(s, {1, false, false});
    MapViewModel model;
    model.setSource(std::make_shared<SnapshotSource>(std::make_shared<mapping::MapSnapshot>(s)));
    model.poll();
    const QImage &img = model.tiles().occupancy();
    ASSERT_EQ(img.width(), 64);
    int exact = 0, worst = 0;
    for (int row = 0; row < 64; ++row)
        for (int col = 0; col < 64; ++col) {
            const std::uint8_t *c = &png.rgb[(std::size_t(63 - row) * 64 + col) * 3];
            const QRgb v = img.pixel(col, 63 - row);
            const int d = std::max({std::abs(qRed(v) - c[0]), std::abs(qGreen(v) - c[1]), std::abs(qBlue(v) - c[2])});
            worst = std::max(worst, d);
            exact += d == 0;
            if (!s.observed(s.index(col, row))) {
                EXPECT_EQ(v, MapColors::kUnknown);
            }
        }
    EXPECT_LE(worst, 1);
    EXPECT_GT(exact, 4096 * 9 / 10);
}

TEST(MapColors, EndsOfTheScaleAreThePngsColours)
{
    const MapColors &c = MapColors::instance();
    EXPECT_EQ(c.occupancy(0.0f, true), qRgb(255, 255, 255));   // surely free: white
    EXPECT_EQ(c.occupancy(0.5f, true), qRgb(222, 205, 170));   // observed, undecided: beige
    EXPECT_EQ(c.occupancy(1.0f, true), qRgb(0, 0, 0));         // surely occupied: black
    EXPECT_EQ(c.occupancy(0.9f, false), MapColors::kUnknown);  // never scanned: grey
    EXPECT_EQ(c.pMin(0.1f, false), 0u);                        // overlays: transparent where unseen
    EXPECT_EQ(c.scanned(0, 14), 0u);
    EXPECT_NE(c.scanned(1, 14), c.scanned(14, 14));
    EXPECT_EQ(qAlpha(c.scanned(14, 14)), MapColors::kOverlayAlpha);
    EXPECT_NE(c.pMin(0.02f, true), c.pMin(0.5f, true));
}
