#include "waterfallbuffer.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace radar::widgets;

namespace {
std::vector<float> row(int width, float value)
{
    return std::vector<float>(static_cast<std::size_t>(width), value);
}
} // namespace

TEST(WaterfallBuffer, LevelsMapLinearlyOntoTheTable)
{
    WaterfallBuffer wf(32);
    wf.setLevels(-100.0f, -20.0f);
    EXPECT_EQ(wf.indexOf(-100.0f), 0);
    EXPECT_EQ(wf.indexOf(-20.0f), 255);
    EXPECT_EQ(wf.indexOf(-200.0f), 0);   // clamped below
    EXPECT_EQ(wf.indexOf(30.0f), 255);   // clamped above
    // (x - low) * 255 / (high - low), truncated.
    EXPECT_EQ(wf.indexOf(-60.0f), static_cast<int>(40.0 * 255.0 / 80.0));
    EXPECT_EQ(wf.indexOf(std::nanf("")), 0);
}

TEST(WaterfallBuffer, RowsAreColouredThroughTheTableNewestFirst)
{
    WaterfallBuffer wf(32);
    wf.setLevels(-100.0f, 0.0f);
    wf.pushRow(row(8, -100.0f), 1.0);
    wf.pushRow(row(8, 0.0f), 2.0);
    ASSERT_EQ(wf.width(), 8);
    ASSERT_EQ(wf.rows(), 2);
    const QImage &img = wf.image();
    EXPECT_EQ(img.format(), QImage::Format_RGB32);
    EXPECT_EQ(img.pixel(3, wf.imageRowOfAge(0)), wf.table()[255]);
    EXPECT_EQ(img.pixel(3, wf.imageRowOfAge(1)), wf.table()[0]);
    EXPECT_DOUBLE_EQ(wf.timeOfAge(0), 2.0);
    EXPECT_DOUBLE_EQ(wf.timeOfAge(1), 1.0);
    EXPECT_EQ(wf.imageRowOfAge(2), -1);
}

TEST(WaterfallBuffer, RingWrapsAndTheTwoSlicesCoverTheHistoryInOrder)
{
    const int history = WaterfallBuffer::kMinHistory;
    WaterfallBuffer wf(history);
    const int pushes = history + 5;
    for (int i = 0; i < pushes; ++i)
        wf.pushRow(row(4, static_cast<float>(i)), i);
    EXPECT_EQ(wf.rows(), history);
    EXPECT_EQ(wf.pushed(), static_cast<std::uint64_t>(pushes));
    for (int age = 0; age < history; ++age)
        EXPECT_FLOAT_EQ(wf.levelAt(age, 2), static_cast<float>(pushes - 1 - age));
    // Walking the slices top to bottom visits the rows newest to oldest.
    const auto slices = wf.slices();
    EXPECT_EQ(slices[0].rowCount + slices[1].rowCount, history);
    int age = 0;
    for (const auto &s : slices)
        for (int r = 0; r < s.rowCount; ++r, ++age)
            EXPECT_EQ(s.sourceRow + r, wf.imageRowOfAge(age));
}

TEST(WaterfallBuffer, NewLevelsRecolourTheStoredRows)
{
    WaterfallBuffer wf(16);
    wf.setLevels(-100.0f, 0.0f);
    wf.pushRow(row(4, -50.0f), 0.0);
    const QRgb before = wf.image().pixel(0, wf.imageRowOfAge(0));
    wf.setLevels(-50.0f, 0.0f);
    EXPECT_NE(wf.image().pixel(0, wf.imageRowOfAge(0)), before);
    EXPECT_EQ(wf.image().pixel(0, wf.imageRowOfAge(0)), wf.table()[0]);
    wf.setLevels(0.0f, 0.0f); // refused: empty range
    EXPECT_FLOAT_EQ(wf.lowDb(), -50.0f);
}

TEST(WaterfallBuffer, ANewWidthOrHistoryStartsAfresh)
{
    WaterfallBuffer wf(16);
    wf.pushRow(row(4, 1.0f), 0.0);
    wf.pushRow(row(6, 1.0f), 1.0);
    EXPECT_EQ(wf.width(), 6);
    EXPECT_EQ(wf.rows(), 1);
    wf.setHistory(100);
    EXPECT_EQ(wf.history(), 100);
    EXPECT_EQ(wf.rows(), 0);
    EXPECT_EQ(wf.image().height(), 100);
    wf.setHistory(1);
    EXPECT_EQ(wf.history(), WaterfallBuffer::kMinHistory);
}
