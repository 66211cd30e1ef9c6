#include "ifplot.h"
#include "livedata.h"
#include "profilemath.h"
#include "profileplot.h"
#include "testsignals.h"
#include "waterfallwidget.h"

#include <QApplication>
#include <QTest>

#include <gtest/gtest.h>

#include <cmath>

using namespace radar;
using namespace radar::widgets;

namespace {
LiveData *fedData(const RadarConfig &config, int frames, double rangeM)
{
    auto *data = new LiveData;
    data->setConfiguration(config, 3, derive(config));
    std::vector<Frame> batch;
    for (int i = 0; i < frames; ++i)
        batch.push_back(test::toneFrame(config, rangeM, static_cast<std::uint64_t>(i + 1), 3));
    data->pushFrames(batch);
    return data;
}
} // namespace

TEST(ProfileMath, LevelAtRangeInterpolatesBetweenBins)
{
    const std::vector<float> db{-10.0f, -20.0f, -40.0f};
    EXPECT_DOUBLE_EQ(levelAtRange(db, 0.5, 0.25), -15.0);
    EXPECT_DOUBLE_EQ(levelAtRange(db, 0.5, 1.0), -40.0);
    EXPECT_TRUE(std::isnan(levelAtRange(db, 0.5, 1.2)));
    EXPECT_NEAR(dbToLinear(-20.0), 0.1, 1e-12);
    EXPECT_NEAR(linearToDb(0.01), -40.0, 1e-9);
}

TEST(ProfileMath, MarkerDifferenceIsBMinusA)
{
    const Marker a{true, 2.0, -30.0}, b{true, 5.5, -45.0};
    EXPECT_TRUE(markerDifferenceText(a, b).contains("3.500"));
    EXPECT_TRUE(markerDifferenceText(a, b).contains("-15.0"));
    EXPECT_TRUE(markerDifferenceText(a, Marker{}).isEmpty());
}

TEST(IfPlot, MarksEveryRampBoundaryAndShadesEachTransition)
{
    RadarConfig config;
    std::unique_ptr<LiveData> data(fedData(config, 2, 4.0));
    IfPlot plot(data.get());
    plot.refresh();
    const DerivedParams d = derive(config);
    const int ramps = static_cast<int>(std::ceil(d.rampsPerCapture));
    EXPECT_EQ(plot.rampMarkCount(), ramps - 1);
    EXPECT_EQ(plot.shadedTransitionCount(), d.transitionSamples > 0 ? ramps : 0);
    EXPECT_EQ(plot.graph(0)->dataCount(), config.adc.samples);
    EXPECT_NEAR(plot.graph(0)->data()->at(config.adc.samples - 1)->key, (config.adc.samples - 1) * 1e3 / d.sampleRateHz, 1e-9);
}

TEST(ProfilePlot, ShowsDetectionsAndMarkersFollowTheLiveTrace)
{
    RadarConfig config;
    config.processing.padding = 8;
    std::unique_ptr<LiveData> data(fedData(config, 5, 6.0));
    ProfilePlot plot(data.get());
    plot.refresh();
    EXPECT_GE(plot.shownDetections(), 1);
    EXPECT_EQ(plot.graph(2)->dataCount(), derive(config).binCount); // live trace
    plot.setMarker(0, 6.0);
    plot.setMarker(1, 1.0);
    const double atTarget = levelAtRange(data->traces().live(), data->binM(), 6.0);
    EXPECT_DOUBLE_EQ(plot.marker(0).levelDb, atTarget);
    EXPECT_GT(plot.marker(0).levelDb, plot.marker(1).levelDb + 20.0);
    ProfileDisplay linear;
    linear.scale = LevelScale::Linear;
    plot.setDisplay(linear);
    EXPECT_NEAR(plot.yAxis->range().upper, 1.0, 1e-12);
    plot.clearMarkers();
    EXPECT_FALSE(plot.marker(0).set);
}

TEST(WaterfallWidget, ReadoutNamesRangeTimeAndLevelUnderTheMouse)
{
    RadarConfig config;
    std::unique_ptr<LiveData> data(fedData(config, 40, 5.0));
    WaterfallWidget w(data.get());
    w.resize(600, 400);
    w.refresh();
    const QString text = w.readoutAt(QPoint(300, 10));
    EXPECT_TRUE(text.contains(" m,")) << text.toStdString();
    EXPECT_TRUE(text.contains("dB")) << text.toStdString();
    EXPECT_TRUE(w.readoutAt(QPoint(2, 2)).isEmpty()); // on the axis, outside the image
    w.setRangeView(2.0, 4.0);
    EXPECT_DOUBLE_EQ(w.viewFromM(), 2.0);
    w.resetView();
    EXPECT_DOUBLE_EQ(w.viewToM(), 0.0);
}

namespace {
// A profile plot of two fed frames, shown at 600 x 300.
struct ShownProfile {
    RadarConfig config;
    std::unique_ptr<LiveData> data{fedData(config, 2, 4.0)};
    ProfilePlot plot{data.get()};
    ShownProfile()
    {
        plot.resize(600, 300);
        plot.show();
    }
};
} // namespace

TEST(PlotBase, RKeyResetsAZoomedView)
{
    ShownProfile shown;
    ProfilePlot &plot = shown.plot;
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&plot));
    plot.refresh();
    const QCPRange home = plot.xAxis->range();
    plot.xAxis->setRange(1.0, 2.0);
    QTest::keyClick(&plot, Qt::Key_R);
    EXPECT_DOUBLE_EQ(plot.xAxis->range().lower, home.lower);
    EXPECT_DOUBLE_EQ(plot.xAxis->range().upper, home.upper);
    // A and B place markers where the mouse is.
    QTest::mouseMove(&plot, QPoint(static_cast<int>(plot.xAxis->coordToPixel(6.0)), 100));
    QTest::keyClick(&plot, Qt::Key_A);
    EXPECT_TRUE(plot.marker(0).set);
    EXPECT_NEAR(plot.marker(0).rangeM, 6.0, 2.0 * (plot.xAxis->range().size() / 600.0));
}

// A replot is painted with the rest of the window (one flush per display tick), not there and
// then: QCustomPlot's default repaint() flushed each plot on its own.
TEST(PlotBase, AReplotPaintsWithTheWindowsNextUpdate)
{
    ShownProfile shown;
    ProfilePlot &plot = shown.plot;
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&plot));
    QApplication::processEvents();
    const std::uint64_t before = plot.paintCount();
    plot.replot(QCustomPlot::rpRefreshHint);
    EXPECT_EQ(plot.paintCount(), before) << "painted inside replot()";
    ASSERT_TRUE(QTest::qWaitFor([&] { return plot.paintCount() > before; }, 2000));
}
