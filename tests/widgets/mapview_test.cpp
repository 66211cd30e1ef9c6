// The map view widget: layer switches, the cursor readout, repainting only on change, fitting,
// exports. Painted offscreen; set RADAR_MAPVIEW_SHOT=<file.png> to keep a picture of the hall.

#include "mapcolors.h"
#include "mapfixture.h"
#include "mappersource.h"
#include "mapview.h"
#include "mapviewmodel.h"
#include "mapviewport.h"

#include <QApplication>
#include <QFileInfo>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

using namespace radar;
using namespace radar::widgets;
using namespace radar::widgets::test;

namespace {

// A 40 x 40-cell map: cell (10, 20) occupied with a normal facing +y, scanned from 5 of 14
// directions with p_min 0.1; cell (30, 5) free; everything else never scanned.
std::shared_ptr<mapping::MapSnapshot> knownCells()
{
    auto s = std::make_shared<mapping::MapSnapshot>(blankSnapshot(0, 0, 40, 40));
    const std::size_t occ = s->index(10, 20), free = s->index(30, 5);
    s->occupancy[occ] = 0.9f;
    s->directions[occ] = 5;
    s->pMin[occ] = 0.1f;
    s->normalY[occ] = 1.0f;
    s->occupancy[free] = 0.05f;
    s->directions[free] = 2;
    s->pMin[free] = 0.3f;
    return s;
}

QPointF cellCentre(const MapView &v, int col, int row)
{
    return const_cast<MapView &>(v).viewport().toScreen({(col + 0.5) * 0.05, (row + 0.5) * 0.05});
}

QRgb pixelAt(MapView &v, const QPointF &p) { return v.grab().toImage().pixel(p.toPoint()); }

int countColour(const QImage &img, QRgb c)
{
    int n = 0;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x)
            n += (img.pixel(x, y) & 0xffffff) == (c & 0xffffff);
    return n;
}

} // namespace

TEST(MapView, ReadoutNamesTheCellsValues)
{
    MapView v;
    v.resize(400, 400);
    v.setSnapshot(knownCells());
    // A point inside cell (10, 20), away from rounding edges of the two-decimal readout.
    const MapReadout r = v.readoutAt(v.viewport().toScreen({0.511, 1.012}));
    ASSERT_TRUE(r.valid);
    EXPECT_EQ(r.cellX, 10);
    EXPECT_EQ(r.cellY, 20);
    EXPECT_NEAR(r.x, 0.511, 1e-6);
    EXPECT_NEAR(r.y, 1.012, 1e-6);
    EXPECT_TRUE(r.observed);
    EXPECT_FLOAT_EQ(r.occupancy, 0.9f);
    EXPECT_TRUE(r.hasPMin);
    EXPECT_FLOAT_EQ(r.pMin, 0.1f);
    EXPECT_TRUE(r.hasNormal);
    EXPECT_NEAR(r.normalDeg, 90, 1e-9);
    EXPECT_EQ(r.scanned, 5);
    EXPECT_EQ(r.directionBins, 14);
    EXPECT_EQ(v.readoutText(r), "x 0.51 m, y 1.01 m: p(O) 0.900, p_min 0.100, normal 90 deg, "
                                "scanned from 5 of 14 directions");
    const MapReadout unseen = v.readoutAt(cellCentre(v, 1, 1));
    EXPECT_TRUE(unseen.valid);
    EXPECT_FALSE(unseen.observed);
    EXPECT_TRUE(v.readoutText(unseen).endsWith("not scanned"));
    const MapReadout outside = v.readoutAt(cellCentre(v, -200, 5));
    EXPECT_FALSE(outside.valid);
    EXPECT_TRUE(v.readoutText(outside).endsWith("outside the map"));
}

TEST(MapView, LayersSwitchWhatIsPainted)
{
    MapView v;
    v.setAutoRefresh(false);
    v.resize(400, 400);
    v.setSnapshot(knownCells());
    for (MapLayer l : {MapLayer::Grid, MapLayer::Normals, MapLayer::Robot, MapLayer::Targets, MapLayer::Trajectory})
        v.setLayerVisible(l, false);
    const QPointF occ = cellCentre(v, 10, 20), free = cellCentre(v, 30, 5);
    const MapColors &c = MapColors::instance();
    EXPECT_EQ(pixelAt(v, occ), c.occupancy(0.9f, true));
    EXPECT_EQ(pixelAt(v, free), c.occupancy(0.05f, true));

    QSignalSpy spy(&v, &MapView::layersChanged);
    v.setLayerVisible(MapLayer::Occupancy, false);
    EXPECT_EQ(spy.count(), 1);
    EXPECT_FALSE(v.isLayerVisible(MapLayer::Occupancy));
    EXPECT_EQ(pixelAt(v, occ), MapColors::kUnknown);
    v.setLayerVisible(MapLayer::Occupancy, false); // no change, no signal
    EXPECT_EQ(spy.count(), 1);

    v.setLayerVisible(MapLayer::Occupancy, true);
    v.setLayerVisible(MapLayer::Scanned, true);
    const QRgb scanned = pixelAt(v, occ);
    EXPECT_NE(scanned, c.occupancy(0.9f, true));
    v.setLayerVisible(MapLayer::Scanned, false);
    v.setLayerVisible(MapLayer::PMin, true);
    const QRgb bounded = pixelAt(v, occ);
    EXPECT_NE(bounded, c.occupancy(0.9f, true));
    EXPECT_NE(bounded, scanned);
    // An unscanned cell stays grey under both overlays.
    v.setLayerVisible(MapLayer::Scanned, true);
    EXPECT_EQ(pixelAt(v, cellCentre(v, 20, 30)), MapColors::kUnknown);
}

TEST(MapView, TrailRobotAndTargetsAreLayersToo)
{
    MapView v;
    v.setAutoRefresh(false);
    v.resize(500, 400);
    auto mapper = hallMapper(120);
    v.setMapper(mapper);
    ASSERT_TRUE(v.model().hasMap());
    EXPECT_GT(v.model().trail().size(), 10u);
    EXPECT_EQ(v.model().posesSeen(), 120u);
    const QRgb blue = qRgb(30, 80, 220);
    EXPECT_GT(countColour(v.grab().toImage(), blue), 50);
    v.setLayerVisible(MapLayer::Trajectory, false);
    EXPECT_EQ(countColour(v.grab().toImage(), blue), 0);

    MapRobot r;
    r.valid = true;
    r.x = 7;
    r.y = 4.5;
    r.beamHeadingDeg = 0;
    v.setRobot(r);
    v.setTargetRanges({2.0, 3.5});
    const auto pts = v.model().targetPoints();
    ASSERT_EQ(pts.size(), 2u);
    EXPECT_NEAR(pts[1].x(), 10.5, 1e-9);
    EXPECT_NEAR(pts[1].y(), 4.5, 1e-9);
    const QRgb orange = qRgb(235, 120, 0);
    EXPECT_GT(countColour(v.grab().toImage(), orange), 10);
    v.setLayerVisible(MapLayer::Targets, false);
    EXPECT_EQ(countColour(v.grab().toImage(), orange), 0);
    const QRgb robot = qRgb(20, 140, 60);
    EXPECT_GT(countColour(v.grab().toImage(), robot), 10);
    v.setLayerVisible(MapLayer::Robot, false);
    EXPECT_EQ(countColour(v.grab().toImage(), robot), 0);
}

TEST(MapView, LogOddsMapsHaveNoPMinOrNormals)
{
    MapViewModel m;
    m.setSource(std::make_shared<MapperSource>(hallMapper(20, mapping::Algorithm::LogOdds)));
    m.poll();
    EXPECT_FALSE(m.layerAvailable(MapLayer::PMin));
    EXPECT_FALSE(m.layerAvailable(MapLayer::Normals));
    EXPECT_TRUE(m.layerAvailable(MapLayer::Scanned));
    MapViewModel radar;
    radar.setSource(std::make_shared<MapperSource>(hallMapper(20)));
    radar.poll();
    EXPECT_TRUE(radar.layerAvailable(MapLayer::PMin));
}

TEST(MapView, RepaintsOnlyWhenSomethingChanged)
{
    MapView v;
    v.setAutoRefresh(false);
    v.resize(300, 200);
    auto mapper = hallMapper(20);
    v.setMapper(mapper);
    v.show();
    for (int i = 0; i < 5; ++i)
        QApplication::processEvents();
    // A refresh redraws a budget of tiles: the first ones draw the rest of the new map.
    for (int i = 0; i < 100 && v.model().pendingTiles() > 0; ++i) {
        v.refresh();
        QApplication::processEvents();
    }
    ASSERT_EQ(v.model().pendingTiles(), 0u);
    const auto painted = v.paintCount();
    EXPECT_GT(painted, 0u);
    for (int i = 0; i < 5; ++i) {
        v.refresh();
        QApplication::processEvents();
    }
    EXPECT_EQ(v.paintCount(), painted);
    mapHall(*mapper, 20, 1, 40);
    v.refresh();
    QApplication::processEvents();
    EXPECT_EQ(v.paintCount(), painted + 1);
}

TEST(MapView, FitsTheMapAndFollowsTheRobot)
{
    MapView v;
    v.setAutoRefresh(false);
    v.resize(600, 400);
    v.setMapper(hallMapper(200));
    const QRectF map = v.model().mapRect();
    const QRectF onScreen = v.viewport().toScreen(map);
    EXPECT_GE(onScreen.left(), -1e-6);
    EXPECT_LE(onScreen.right(), 600 + 1e-6);
    EXPECT_GE(onScreen.top(), -1e-6);
    EXPECT_LE(onScreen.bottom(), 400 + 1e-6);
    EXPECT_TRUE(std::abs(onScreen.width() - (600 - 24)) < 1e-6 || std::abs(onScreen.height() - (400 - 24)) < 1e-6);

    QSignalSpy spy(&v, &MapView::followRobotChanged);
    v.setFollowRobot(true);
    MapRobot r;
    r.valid = true;
    r.x = 3;
    r.y = 2;
    v.setRobot(r);
    EXPECT_EQ(spy.count(), 1);
    const QPointF c = v.viewport().toScreen({3, 2});
    EXPECT_NEAR(c.x(), 300, 1e-9);
    EXPECT_NEAR(c.y(), 200, 1e-9);
}

TEST(MapView, ExportsTheViewAndRadarMapsFiles)
{
    QTemporaryDir dir;
    MapView v;
    v.setAutoRefresh(false);
    v.resize(640, 480);
    QString error;
    EXPECT_FALSE(v.exportRosMap(dir.filePath("none"), &error));
    EXPECT_FALSE(error.isEmpty());
    v.setMapper(hallMapper(300));
    v.setLayerVisible(MapLayer::Scanned, false);
    const QString view = dir.filePath("view.png");
    ASSERT_TRUE(v.exportViewPng(view, &error)) << error.toStdString();
    const QImage img(view);
    EXPECT_EQ(img.size(), QSize(640, 480));
    ASSERT_TRUE(v.exportRosMap(dir.filePath("hall"), &error)) << error.toStdString();
    EXPECT_TRUE(QFileInfo::exists(dir.filePath("hall.yaml")));
    EXPECT_TRUE(QFileInfo::exists(dir.filePath("hall.pgm")));
    ASSERT_TRUE(v.exportColourPng(dir.filePath("hall.png"), &error));
    EXPECT_FALSE(QImage(dir.filePath("hall.png")).isNull());
    EXPECT_FALSE(v.exportViewPng(dir.filePath("no/such/dir/view.png"), &error));
    EXPECT_TRUE(error.contains("no/such/dir"));
    if (const QByteArray shot = qgetenv("RADAR_MAPVIEW_SHOT"); !shot.isEmpty()) {
        v.setLayerVisible(MapLayer::Normals, true);
        v.exportViewPng(QString::fromLocal8Bit(shot));
        v.viewport().zoomAt({320, 240}, 10);
        v.exportViewPng(QString::fromLocal8Bit(shot).replace(".png", "-zoom.png"));
        v.fitToMap();
        v.setLayerVisible(MapLayer::Scanned, true);
        v.exportViewPng(QString::fromLocal8Bit(shot).replace(".png", "-scanned.png"));
        v.setLayerVisible(MapLayer::Scanned, false);
        v.setLayerVisible(MapLayer::PMin, true);
        v.exportViewPng(QString::fromLocal8Bit(shot).replace(".png", "-pmin.png"));
    }
}

// In a small view (the Map dock on a laptop screen) the legend of every layer would cover half
// the map: it folds to its button, and a click on the button opens or folds it.
TEST(MapView, TheLegendFoldsInASmallViewAndOpensOnClick)
{
    MapView big;
    big.setAutoRefresh(false);
    big.resize(900, 700);
    big.setMapper(hallMapper(60));
    const MapLegend::Layout open = big.legendLayout();
    EXPECT_TRUE(open.open) << "room enough: the legend is shown";
    EXPECT_LE(open.box.width(), MapLegend::kMaxWidthPart * 900);
    EXPECT_LE(open.box.right(), 900);

    MapView v;
    v.setAutoRefresh(false);
    v.resize(360, 260);
    v.setMapper(hallMapper(60));
    const MapLegend::Layout folded = v.legendLayout();
    ASSERT_FALSE(folded.button.isEmpty());
    EXPECT_FALSE(folded.open);
    EXPECT_LT(folded.box.width() * folded.box.height(), 0.05 * 360 * 260) << "folded, it covers a corner only";
    EXPECT_GE(folded.box.left(), 0);
    EXPECT_LE(folded.box.right(), 360);
    QTest::mouseClick(&v, Qt::LeftButton, {}, folded.button.center().toPoint());
    const MapLegend::Layout opened = v.legendLayout();
    EXPECT_TRUE(opened.open) << "a click on the button opens it whatever the size";
    EXPECT_GT(opened.box.height(), 3 * folded.box.height());
    QTest::mouseClick(&v, Qt::LeftButton, {}, opened.button.center().toPoint());
    EXPECT_FALSE(v.legendLayout().open);
    // A click on the map itself is a drag, not a legend click.
    QTest::mouseClick(&v, Qt::LeftButton, {}, QPoint(60, 200));
    EXPECT_FALSE(v.legendLayout().open);
}

// A drive's map grows: until the user zooms or pans the whole map stays in view; after that the
// view is the user's, and F (fit) hands it back.
TEST(MapView, TheGrowingMapStaysInViewUntilTheUserZooms)
{
    MapView v;
    v.setAutoRefresh(false);
    v.resize(400, 300);
    std::shared_ptr<mapping::Mapper> mapper = mapping::makeMapper(mapping::Algorithm::Radar, mapping::MappingParams{});
    mapHall(*mapper, 0, 10, 400); // the drive's start
    v.setMapper(mapper);
    const auto inView = [&] {
        const QRectF s = v.viewport().toScreen(v.model().mapRect());
        return s.left() >= -1e-6 && s.top() >= -1e-6 && s.right() <= 400 + 1e-6 && s.bottom() <= 300 + 1e-6;
    };
    const QRectF first = v.model().mapRect();
    mapHall(*mapper, 10, 190, 400);
    v.refresh();
    ASSERT_NE(v.model().mapRect(), first) << "the map grew";
    EXPECT_TRUE(inView()) << "refitted to the grown map";
    EXPECT_FALSE(v.userMovedView());

    QWheelEvent wheel(QPointF(200, 150), v.mapToGlobal(QPointF(200, 150)), QPoint(), QPoint(0, 480), Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(&v, &wheel);
    EXPECT_TRUE(v.userMovedView());
    const double scale = v.viewport().scale();
    mapHall(*mapper, 200, 200, 400);
    v.refresh();
    EXPECT_DOUBLE_EQ(v.viewport().scale(), scale) << "the user's zoom holds";
    QTest::keyClick(&v, Qt::Key_F);
    EXPECT_FALSE(v.userMovedView());
    EXPECT_TRUE(inView());
}
