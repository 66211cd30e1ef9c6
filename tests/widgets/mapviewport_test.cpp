#include "mapviewport.h"

#include <gtest/gtest.h>

using namespace radar::widgets;

namespace {
void expectNear(const QPointF &a, const QPointF &b, double tol = 1e-9)
{
    EXPECT_NEAR(a.x(), b.x(), tol);
    EXPECT_NEAR(a.y(), b.y(), tol);
}
} // namespace

TEST(MapViewport, ScreenAndWorldAreInverseWithYUp)
{
    MapViewport v;
    v.setSize({800, 600});
    v.setScale(50);
    v.centreOn({10, -3});
    expectNear(v.toScreen({10, -3}), {400, 300});
    // One metre east is 50 px right; one metre north is 50 px up (smaller screen y).
    expectNear(v.toScreen({11, -3}), {450, 300});
    expectNear(v.toScreen({10, -2}), {400, 250});
    for (QPointF s : {QPointF(0, 0), QPointF(123.5, 77.25), QPointF(800, 600)})
        expectNear(v.toScreen(v.toWorld(s)), s);
    const QRectF vis = v.visibleWorld();
    EXPECT_NEAR(vis.left(), 10 - 8, 1e-9);
    EXPECT_NEAR(vis.right(), 10 + 8, 1e-9);
    EXPECT_NEAR(vis.top(), -3 - 6, 1e-9);
    EXPECT_NEAR(vis.bottom(), -3 + 6, 1e-9);
    // A world rect maps onto the screen rect between its corners.
    const QRectF r = v.toScreen(QRectF(10, -3, 2, 1));
    expectNear(r.topLeft(), {400, 250});
    expectNear(r.bottomRight(), {500, 300});
}

TEST(MapViewport, ZoomKeepsTheWorldPointUnderTheCursor)
{
    MapViewport v;
    v.setSize({640, 480});
    v.setScale(20);
    v.centreOn({3, 4});
    for (QPointF cursor : {QPointF(17, 433), QPointF(320, 240), QPointF(600, 12)})
        for (double f : {1.2, 1 / 1.2, 7.0, 0.05}) {
            const QPointF before = v.toWorld(cursor);
            const double scale = v.scale();
            v.zoomAt(cursor, f);
            expectNear(v.toWorld(cursor), before, 1e-9);
            EXPECT_NEAR(v.scale(), std::clamp(scale * f, MapViewport::kMinScale, MapViewport::kMaxScale), 1e-9);
        }
}

TEST(MapViewport, ZoomIsClampedAndStillKeepsTheCursorPoint)
{
    MapViewport v;
    v.setSize({640, 480});
    v.setScale(1000);
    const QPointF cursor(100, 100), before = v.toWorld(cursor);
    v.zoomAt(cursor, 100);
    EXPECT_DOUBLE_EQ(v.scale(), MapViewport::kMaxScale);
    expectNear(v.toWorld(cursor), before, 1e-9);
    v.zoomAt(cursor, 0); // not a zoom: nothing changes
    v.zoomAt(cursor, std::nan(""));
    EXPECT_DOUBLE_EQ(v.scale(), MapViewport::kMaxScale);
}

TEST(MapViewport, PanMovesTheWorldWithTheDrag)
{
    MapViewport v;
    v.setSize({640, 480});
    v.setScale(40);
    const QPointF grabbed = v.toWorld({100, 200});
    v.panBy({30, -50});
    expectNear(v.toScreen(grabbed), {130, 150});
}

TEST(MapViewport, FitShowsTheWholeRectCentredWithTheMargin)
{
    MapViewport v;
    v.setSize({800, 600});
    const QRectF map(-5, 2, 100, 20); // wide: the width decides
    v.fit(map, 10);
    EXPECT_NEAR(v.scale(), 780.0 / 100, 1e-9);
    expectNear(v.centre(), map.center());
    EXPECT_NEAR(v.toScreen(map.topLeft()).x(), 10, 1e-9);
    EXPECT_NEAR(v.toScreen(map.topRight()).x(), 790, 1e-9);
    const QRectF tall(0, 0, 10, 100); // tall: the height decides
    v.fit(tall, 10);
    EXPECT_NEAR(v.scale(), 580.0 / 100, 1e-9);
    EXPECT_NEAR(v.toScreen({0, 100}).y(), 10, 1e-9);
    EXPECT_NEAR(v.toScreen({0, 0}).y(), 590, 1e-9);
    const double before = v.scale();
    v.fit(QRectF(0, 0, 0, 5)); // empty: ignored
    EXPECT_DOUBLE_EQ(v.scale(), before);
}
