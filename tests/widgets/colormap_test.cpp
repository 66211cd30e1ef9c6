#include "colormap.h"

#include <gtest/gtest.h>

using namespace radar::widgets;

TEST(ColorMap, ViridisEndsAtThePublishedColours)
{
    const ColorTable t = makeColorTable(ColorMapKind::Viridis);
    // matplotlib's viridis: #440154 at 0, #fde725 at 1.
    EXPECT_NEAR(qRed(t[0]), 0x44, 1);
    EXPECT_NEAR(qGreen(t[0]), 0x01, 1);
    EXPECT_NEAR(qBlue(t[0]), 0x54, 1);
    EXPECT_NEAR(qRed(t[255]), 0xfd, 1);
    EXPECT_NEAR(qGreen(t[255]), 0xe7, 1);
    EXPECT_NEAR(qBlue(t[255]), 0x25, 1);
}

TEST(ColorMap, GreyIsALinearRampAndEveryEntryIsOpaque)
{
    const ColorTable grey = makeColorTable(ColorMapKind::Grey);
    for (int i = 0; i < 256; ++i) {
        EXPECT_EQ(qRed(grey[i]), i);
        EXPECT_EQ(qGreen(grey[i]), i);
        EXPECT_EQ(qBlue(grey[i]), i);
    }
    for (auto kind : {ColorMapKind::Viridis, ColorMapKind::Turbo, ColorMapKind::Grey})
        for (QRgb c : makeColorTable(kind))
            EXPECT_EQ(qAlpha(c), 255);
}

TEST(ColorMap, TurboDiffersFromViridisAndNamesMatchTheKinds)
{
    EXPECT_NE(makeColorTable(ColorMapKind::Turbo), makeColorTable(ColorMapKind::Viridis));
    EXPECT_EQ(colorMapNames().size(), 3);
}
