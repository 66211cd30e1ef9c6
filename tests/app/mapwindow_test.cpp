// The main window's seams and the map options (issue 13): registered views, the Map dock, the
// window within the screen, the Connection dock during a replay, and --map / --drive /
// --export-map on the command line.
#include "mainwindow.h"
#include "mapdock.h"
#include "mapfeeder.h"
#include "mapview.h"
#include "mapviewmodel.h"
#include "options.h"
#include "replaypanel.h"
#include "session.h"

#include "profileview.h"
#include "waterfallview.h"

#include "devicespanel.h"
#include "recorder.h"

#include "configjson.h"

#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QLabel>
#include <QGuiApplication>
#include <QScreen>
#include <QTemporaryDir>
#include <QTemporaryFile>

#include <nlohmann/json.hpp>

#include "waitfor.h"

#include <gtest/gtest.h>

using namespace radar;
using namespace radar::workbench;
using radar::test::waitFor;

namespace {
ParseResult parse(QStringList args, Options &o, QString &m)
{
    args.prepend("radar-workbench");
    return parseOptions(args, o, m);
}

// A short recording whose frames carry a pose and a sweeper angle of 12.5 deg.
void recordSwept(const std::string &path)
{
    const RadarConfig config;
    recording::Recorder rec;
    recording::SessionInfo info;
    info.idn = "IGEP,Lambda-SIM,SIM0001,test";
    info.source = "tcp://127.0.0.1:5025";
    ASSERT_TRUE(rec.create(path, info)) << rec.lastError();
    ASSERT_TRUE(rec.addConfig(1, toJson(config, 1).dump(), toJson(derive(config)).dump())) << rec.lastError();
    for (std::uint64_t seq = 1; seq <= 40; ++seq) {
        Frame f;
        f.seq = seq;
        f.tNs = 1'000'000'000ull + seq * 4'000'000ull;
        f.configId = 1;
        f.ifCodes.assign(static_cast<std::size_t>(config.adc.samples), 0);
        f.pose = {1.0f + 0.01f * seq, 2.0f, 0.0f, 90.0f};
        f.sweeperDeg = 12.5f;
        ASSERT_TRUE(rec.writeFrame(f)) << rec.lastError();
    }
    ASSERT_TRUE(rec.close()) << rec.error();
}
} // namespace

TEST(MapOptions, DriveImpliesMapAndExportNeedsAnExistingFolder)
{
    Options o;
    QString m;
    ASSERT_EQ(parse({"--drive", "--fast"}, o, m), ParseResult::Run) << m.toStdString();
    EXPECT_TRUE(o.drive);
    EXPECT_TRUE(o.map);
    EXPECT_TRUE(o.fast);
    Options plain;
    ASSERT_EQ(parse({}, plain, m), ParseResult::Run);
    EXPECT_FALSE(plain.map);
    QTemporaryDir dir;
    Options e;
    ASSERT_EQ(parse({"--export-map", dir.filePath("hall")}, e, m), ParseResult::Run) << m.toStdString();
    EXPECT_TRUE(e.map) << "--export-map needs the live map";
    EXPECT_EQ(e.exportMapPrefix, dir.filePath("hall"));
    Options bad;
    ASSERT_EQ(parse({"--export-map", dir.filePath("no/such/folder/hall")}, bad, m), ParseResult::Error);
    EXPECT_TRUE(m.contains("does not exist")) << m.toStdString();
    QTemporaryFile rec;
    ASSERT_TRUE(rec.open());
    ASSERT_EQ(parse({"--replay", rec.fileName(), "--drive"}, bad, m), ParseResult::Error);
    EXPECT_TRUE(m.contains("--drive")) << m.toStdString();
}

TEST(MapWindow, ViewsAreRegisteredAndTheMapDockIsOneOfThem)
{
    Session session;
    MainWindow w(&session);
    QStringList names;
    for (const RegisteredView &v : w.views())
        names << v.name;
    EXPECT_EQ(names, (QStringList{"if", "profile", "waterfall"}));
    EXPECT_EQ(w.mapDock(), nullptr) << "no map unless asked for";
    w.showMap(session.enableMap());
    ASSERT_NE(w.mapDock(), nullptr);
    EXPECT_EQ(w.views().back().name, "map");
    EXPECT_NE(w.findChild<QDockWidget *>("mapDock"), nullptr);
    EXPECT_TRUE(session.sinks().contains(session.map()));
    EXPECT_EQ(w.paintCount(), w.profilePaints() + w.waterfallPaints() + w.ifPaints());
}

namespace {
// Every visible dock gets at least what its content needs (else the content is cut off), and
// no dock reaches past the window.
void expectNothingClipped(const MainWindow &w)
{
    for (const QDockWidget *d : w.findChildren<QDockWidget *>()) {
        if (d->isHidden() || !d->widget() || d->widget()->visibleRegion().isEmpty())
            continue; // a hidden tab of a tabbed pair
        const QSize need = d->widget()->minimumSizeHint(), have = d->widget()->size();
        EXPECT_GE(have.width(), need.width()) << d->objectName().toStdString();
        EXPECT_GE(have.height(), need.height()) << d->objectName().toStdString();
        const QRect inWindow(d->mapTo(&w, QPoint(0, 0)), d->size());
        EXPECT_TRUE(w.rect().contains(inWindow)) << d->objectName().toStdString();
    }
}
} // namespace

TEST(MapWindow, OpensWithinTheAvailableScreen)
{
    Session session;
    MainWindow w(&session);
    w.showMap(session.enableMap());
    w.show();
    QApplication::processEvents();
    const QRect avail = QGuiApplication::primaryScreen()->availableGeometry();
    EXPECT_LE(w.width(), avail.width());
    EXPECT_LE(w.height(), avail.height());
    EXPECT_LE(w.width(), 1400);
    EXPECT_LE(w.minimumSizeHint().width(), avail.width()) << "the layout itself fits the screen";
    EXPECT_LE(w.minimumSizeHint().height(), avail.height());
    EXPECT_TRUE(avail.contains(w.geometry())) << "placed inside the screen";
    expectNothingClipped(w);
}

// A 1280 x 720 screen (a lab laptop's, less than the 1366 x 768 one the issue names) with the
// Map dock: the plots, the map and every dock are usable.
TEST(MapWindow, IsUsableAt1280x720WithTheMapDock)
{
    Session session;
    MainWindow w(&session);
    w.showMap(session.enableMap());
    w.fitTo(QRect(0, 0, 1280, 720));
    w.show();
    for (int i = 0; i < 3; ++i)
        QApplication::processEvents();
    EXPECT_LE(w.width(), 1280);
    EXPECT_LE(w.height(), 720);
    expectNothingClipped(w);
    const QSize map = w.mapDock()->view()->size();
    EXPECT_GE(map.width(), 320) << "the map gets a usable share of the width";
    EXPECT_GE(map.height(), 200);
    for (QWidget *plot : {static_cast<QWidget *>(w.profile()), static_cast<QWidget *>(w.waterfallView())}) {
        EXPECT_GE(plot->width(), 400) << "the plots keep the middle";
        EXPECT_GE(plot->height(), 180);
    }
    EXPECT_FALSE(w.mapDock()->visibleRegion().isEmpty()) << "the map dock is the raised tab";
}

TEST(MapWindow, ReplaySaysWhatIsPlayingAndShowsTheStampedAngles)
{
    QTemporaryDir dir;
    const std::string path = dir.filePath("swept.sqlite").toStdString();
    recordSwept(path);
    if (HasFatalFailure())
        return;
    Session session;
    MapFeeder *feeder = session.enableMap();
    Options o;
    o.source = Options::Source::Replay;
    o.replayPath = QString::fromStdString(path);
    QString error;
    ASSERT_TRUE(session.start(o, error)) << error.toStdString();
    MainWindow w(&session);
    w.showMap(feeder);
    EXPECT_TRUE(w.showsReplay()) << "the Connection dock shows the replay, not an address to connect to";
    const QString text = w.replayPanel()->text();
    EXPECT_TRUE(text.contains("swept.sqlite")) << text.toStdString();
    EXPECT_TRUE(text.contains("Lambda-SIM")) << text.toStdString();
    EXPECT_FALSE(w.mapDock()->driveButtonsEnabled()) << "a replay has no simulator to drive";
    ASSERT_TRUE(waitFor([&] { return feeder->counters().received >= 40; }, 20000));
    ASSERT_TRUE(waitFor([&] { return w.findChild<widgets::DevicesPanel *>()->poseText().contains("12.5"); }, 5000))
        << w.findChild<widgets::DevicesPanel *>()->poseText().toStdString();
    ASSERT_TRUE(feeder->waitIdle(10000));
    EXPECT_EQ(feeder->counters().mapped, 40u);
    w.mapDock()->refresh();
    EXPECT_TRUE(w.mapDock()->countsText().contains("40")) << w.mapDock()->countsText().toStdString();
}

TEST(MapWindow, TheDriveButtonsNeedAConnection)
{
    Session session;
    MapFeeder *feeder = session.enableMap();
    MainWindow w(&session);
    w.showMap(feeder);
    EXPECT_FALSE(w.mapDock()->driveButtonsEnabled()) << "nothing to drive before the connection";
    Options o;
    o.source = Options::Source::BuiltInSim;
    QString error;
    ASSERT_TRUE(session.start(o, error)) << error.toStdString();
    ASSERT_TRUE(waitFor([&] { return session.client()->state() == client::RadarClient::State::Connected; }, 15000));
    EXPECT_TRUE(w.mapDock()->driveButtonsEnabled());
    session.stop();
    ASSERT_TRUE(waitFor([&] { return !w.mapDock()->driveButtonsEnabled(); }, 5000)) << "disabled again once the link is gone";
}

// During a fast drive the counts change on every display tick; the view follows every tick,
// the texts under it only a few times a second (each new text costs the dock and the window a
// layout pass, and nobody reads 60 numbers a second).
TEST(MapWindow, TheTextsUnderTheMapChangeAFewTimesASecondWhileTheViewFollowsEveryTick)
{
    Session session;
    MapFeeder *feeder = session.enableMap();
    Options o;
    o.source = Options::Source::BuiltInSim;
    o.scenePath = QStringLiteral(RADAR_SOURCE_DIR "/resources/scenes/entrance-hall.json");
    o.fast = true;
    o.drive = true;
    o.map = true;
    QString error;
    ASSERT_TRUE(session.start(o, error)) << error.toStdString();
    MainWindow w(&session);
    w.showMap(feeder);
    w.show();
    ASSERT_TRUE(waitFor([&] { return feeder->counters().mapped >= 200; }, 30000));
    const QLabel *counts = w.mapDock()->findChild<QLabel *>(QStringLiteral("mapCounts"));
    ASSERT_NE(counts, nullptr);
    QElapsedTimer clock;
    clock.start();
    int textChanges = 0, viewChanges = 0, refreshes = 0;
    QString text = counts->text();
    std::uint64_t shown = w.mapDock()->view()->model().shownVersion();
    while (clock.elapsed() < 150) {
        const std::uint64_t before = feeder->counters().mapped;
        ASSERT_TRUE(waitFor([&] { return feeder->counters().mapped > before; }, 10000));
        w.mapDock()->refresh();
        ++refreshes;
        textChanges += counts->text() != text;
        text = counts->text();
        viewChanges += w.mapDock()->view()->model().shownVersion() != shown;
        shown = w.mapDock()->view()->model().shownVersion();
    }
    ASSERT_GT(refreshes, 5);
    EXPECT_LE(textChanges, 150 / MapDock::kTextIntervalMs + 1) << refreshes << " refreshes";
    EXPECT_EQ(viewChanges, refreshes) << "the view took every refresh's new measurements";
    session.stop();
}
