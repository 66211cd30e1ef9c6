// The workbench's range calibration control (issue 12): a loaded file applies to LiveData's
// targets, shows in the status bar, is remembered in QSettings for the next start; a bad file is
// refused naming the key and changes nothing; Clear goes back to the radar's ranges.
#include "rangecalibrationcontrol.h"

#include "livedata.h"
#include "mainwindow.h"
#include "mapfeeder.h"
#include "session.h"

#include "configjson.h"

#include <QAction>
#include <QFile>
#include <QLabel>
#include <QMainWindow>
#include <QMenuBar>
#include <QMenu>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace radar;
using namespace radar::workbench;

namespace {

QString writeFile(const QTemporaryDir &dir, const QString &name, const std::string &text)
{
    const QString path = dir.filePath(name);
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(QByteArray::fromStdString(text));
    return path;
}

std::string calibrationText(double scale, double offset)
{
    RangeCalibration c;
    c.scale = scale;
    c.offsetM = offset;
    c.date = "2026-12-15T10:00:00Z";
    c.server = "test";
    return rangeCalibrationText(c);
}

QLabel *statusLabel(QMainWindow &w)
{
    return w.statusBar()->findChild<QLabel *>(QStringLiteral("rangeCalibrationLabel"));
}

} // namespace

TEST(RangeCalibrationControl, LoadAppliesShowsAndIsRememberedClearUndoesIt)
{
    QSettings().remove(QStringLiteral("rangeCalibration/path"));
    QTemporaryDir dir;
    const QString good = writeFile(dir, "cal.json", calibrationText(1.02, 0.05));
    widgets::LiveData data;
    QMainWindow window;
    auto *control = new RangeCalibrationControl(&data, nullptr, window.statusBar(), &window);
    QMenu menu;
    control->addActions(&menu);
    QAction *clear = menu.findChild<QAction *>(QStringLiteral("clearRangeCalibration"));
    ASSERT_NE(clear, nullptr);
    EXPECT_FALSE(clear->isEnabled());
    EXPECT_FALSE(data.rangeCalibration());
    QString error;
    ASSERT_TRUE(control->load(good, error)) << error.toStdString();
    ASSERT_TRUE(data.rangeCalibration());
    EXPECT_DOUBLE_EQ(data.rangeCalibration()->scale, 1.02);
    EXPECT_TRUE(clear->isEnabled());
    ASSERT_NE(statusLabel(window), nullptr);
    EXPECT_FALSE(statusLabel(window)->isHidden());
    EXPECT_EQ(statusLabel(window)->text(), control->statusText());
    EXPECT_TRUE(control->statusText().contains("1.0200")) << control->statusText().toStdString();
    EXPECT_EQ(QSettings().value(QStringLiteral("rangeCalibration/path")).toString(), good);

    // The next start takes it up again.
    widgets::LiveData next;
    QMainWindow window2;
    RangeCalibrationControl restored(&next, nullptr, window2.statusBar(), &window2);
    ASSERT_TRUE(next.rangeCalibration());
    EXPECT_DOUBLE_EQ(next.rangeCalibration()->offsetM, 0.05);

    // A bad file: refused naming the key, the calibration in use stays.
    const QString bad = writeFile(dir, "bad.json", calibrationText(1.02, 0.05).replace(0, 1, "{\"extra\": 1, "));
    EXPECT_FALSE(control->load(bad, error));
    EXPECT_TRUE(error.contains("extra")) << error.toStdString();
    EXPECT_TRUE(error.contains(bad)) << error.toStdString();
    EXPECT_EQ(control->path(), good);
    EXPECT_DOUBLE_EQ(data.rangeCalibration()->scale, 1.02);

    clear->trigger();
    EXPECT_FALSE(data.rangeCalibration());
    EXPECT_TRUE(statusLabel(window)->isHidden());
    EXPECT_FALSE(clear->isEnabled());
    EXPECT_FALSE(QSettings().contains(QStringLiteral("rangeCalibration/path")));
}

TEST(RangeCalibrationControl, ARememberedFileThatNoLongerReadsIsForgottenSayingWhy)
{
    QSettings().setValue(QStringLiteral("rangeCalibration/path"), QStringLiteral("/nonexistent/cal.json"));
    widgets::LiveData data;
    QMainWindow window;
    RangeCalibrationControl control(&data, nullptr, window.statusBar(), &window);
    EXPECT_FALSE(data.rangeCalibration());
    EXPECT_FALSE(QSettings().contains(QStringLiteral("rangeCalibration/path")));
    EXPECT_TRUE(window.statusBar()->currentMessage().contains("/nonexistent/cal.json"))
        << window.statusBar()->currentMessage().toStdString();
}

TEST(RangeCalibrationControl, TheLiveMapIsMadeAgainWithIt)
{
    QSettings().remove(QStringLiteral("rangeCalibration/path"));
    QTemporaryDir dir;
    widgets::LiveData data;
    MapFeeder map;
    QMainWindow window;
    RangeCalibrationControl control(&data, &map, window.statusBar(), &window);
    EXPECT_FALSE(map.settings().rangeCalibration);
    QString error;
    ASSERT_TRUE(control.load(writeFile(dir, "cal.json", calibrationText(0.98, -0.02)), error)) << error.toStdString();
    ASSERT_TRUE(map.settings().rangeCalibration);
    EXPECT_DOUBLE_EQ(map.settings().rangeCalibration->scale, 0.98);
    control.clear();
    EXPECT_FALSE(map.settings().rangeCalibration);
}

TEST(RangeCalibrationControl, TheMainWindowsCharacterizeMenuHasLoadAndClear)
{
    QSettings().remove(QStringLiteral("rangeCalibration/path"));
    Session session; // not started: no radar needed
    MainWindow w(&session);
    QMenu *characterize = nullptr;
    for (QAction *a : w.menuBar()->actions())
        if (a->menu() && a->menu()->findChild<QAction *>(QStringLiteral("loadRangeCalibration")))
            characterize = a->menu();
    ASSERT_NE(characterize, nullptr);
    EXPECT_TRUE(characterize->title().contains("Characterize")) << characterize->title().toStdString();
    EXPECT_NE(characterize->findChild<QAction *>(QStringLiteral("clearRangeCalibration")), nullptr);
    EXPECT_NE(w.findChild<RangeCalibrationControl *>(QStringLiteral("RangeCalibrationControl")), nullptr);
}

TEST(RangeCalibrationControl, WarnsWhenTheRadarRunsAnotherConfiguration)
{
    QTemporaryDir dir;
    QSettings().remove(QStringLiteral("rangeCalibration/path"));
    widgets::LiveData data;
    QMainWindow w;
    RangeCalibrationControl control(&data, nullptr, w.statusBar(), &w);
    RadarConfig measured;
    RangeCalibration c;
    c.scale = 1.01;
    c.date = "2026-12-15T10:00:00Z";
    c.server = "test";
    c.config = toJson(measured, 1);
    QString error;
    ASSERT_TRUE(control.load(writeFile(dir, "cal.json", rangeCalibrationText(c)), error)) << error.toStdString();
    control.setRadarConfig(toJson(measured, 7));
    EXPECT_TRUE(control.mismatch().empty());
    EXPECT_FALSE(control.statusText().contains("another configuration"));
    RadarConfig other = measured;
    other.adc.samples *= 2;
    control.setRadarConfig(toJson(other, 8));
    ASSERT_EQ(control.mismatch(), (std::vector<std::string>{"samples"}));
    EXPECT_TRUE(statusLabel(w)->text().contains("another configuration: samples")) << statusLabel(w)->text().toStdString();
    control.clear();
}
