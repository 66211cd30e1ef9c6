// MainWindow's registered views (plots, waterfall, map), the Map dock, the window's size on the
// screen and the Connection dock during a replay (split from mainwindow.cpp).
#include "mainwindow.h"

#include "mapdock.h"
#include "mapfeeder.h"
#include "replaycontroller.h"
#include "replaypanel.h"
#include "session.h"

#include "ifplot.h"
#include "profileview.h"
#include "waterfallview.h"
#include "waterfallwidget.h"

#include <QDockWidget>
#include <QGuiApplication>
#include <QMenu>
#include <QScreen>
#include <QStackedWidget>

#include <algorithm>

namespace radar::workbench {

void MainWindow::registerView(RegisteredView view)
{
    m_views.push_back(std::move(view));
}

void MainWindow::registerPlotViews()
{
    RegisteredView ifView;
    ifView.name = QStringLiteral("if");
    ifView.refresh = [this] { m_ifPlot->refresh(); };
    ifView.reset = [this] {
        m_ifPlot->resetView();
        m_ifPlot->replot();
    };
    ifView.paints = [this] { return m_ifPlot->paintCount(); };
    registerView(std::move(ifView));

    RegisteredView profile;
    profile.name = QStringLiteral("profile");
    profile.refresh = [this] { m_profile->plot()->refresh(); };
    profile.reset = [this] {
        m_profile->plot()->resetView();
        m_profile->plot()->replot();
    };
    profile.save = [this](QSettings &s) {
        const widgets::ProfileDisplay d = m_profile->display();
        s.setValue(QStringLiteral("linear"), d.scale == widgets::LevelScale::Linear);
        s.setValue(QStringLiteral("average"), d.average);
        s.setValue(QStringLiteral("peak"), d.peakHold);
        s.setValue(QStringLiteral("min"), d.minHold);
        s.setValue(QStringLiteral("reference"), d.referenceDb);
        s.setValue(QStringLiteral("range"), d.dynamicRangeDb);
    };
    profile.load = [this](QSettings &s) {
        widgets::ProfileDisplay d;
        d.scale = s.value(QStringLiteral("linear"), false).toBool() ? widgets::LevelScale::Linear : widgets::LevelScale::Db;
        d.average = s.value(QStringLiteral("average"), true).toBool();
        d.peakHold = s.value(QStringLiteral("peak"), false).toBool();
        d.minHold = s.value(QStringLiteral("min"), false).toBool();
        d.referenceDb = s.value(QStringLiteral("reference"), 0.0).toDouble();
        d.dynamicRangeDb = s.value(QStringLiteral("range"), 100.0).toDouble();
        m_profile->setDisplay(d);
    };
    profile.paints = [this] { return m_profile->plot()->paintCount(); };
    registerView(std::move(profile));

    RegisteredView waterfall;
    waterfall.name = QStringLiteral("waterfall");
    waterfall.refresh = [this] { m_waterfall->waterfall()->refresh(); };
    waterfall.reset = [this] { m_waterfall->waterfall()->resetView(); };
    waterfall.save = [this](QSettings &s) {
        s.setValue(QStringLiteral("history"), m_waterfall->history());
        s.setValue(QStringLiteral("colormap"), m_waterfall->colorMapIndex());
    };
    waterfall.load = [this](QSettings &s) {
        m_waterfall->setHistory(s.value(QStringLiteral("history"), 2000).toInt());
        m_waterfall->setColorMap(s.value(QStringLiteral("colormap"), 0).toInt());
    };
    waterfall.paints = [this] { return m_waterfall->waterfall()->paintCount(); };
    registerView(std::move(waterfall));
}

void MainWindow::showMap(MapFeeder *feeder)
{
    if (m_mapDock || !feeder)
        return;
    m_mapDock = new MapDock(m_session, feeder, this);
    QDockWidget *dock = addDock(tr("Map"), QStringLiteral("mapDock"), m_mapDock, Qt::RightDockWidgetArea);
    // The map wants the room: the whole right-hand column, the IF plot, devices and recording
    // as tabs beside it (the Map dock shows the pose and the stamped angles itself).
    if (auto *ifDock = findChild<QDockWidget *>(QStringLiteral("ifDock")))
        tabifyDockWidget(ifDock, dock); // the map joins the IF plot's place ...
    for (const char *name : {"devicesDock", "recordingDock"})
        if (auto *other = findChild<QDockWidget *>(QLatin1String(name)))
            tabifyDockWidget(dock, other); // ... and the others join the map's tabs
    dock->raise();
    if (m_viewMenu)
        m_viewMenu->insertAction(m_viewMenu->actions().value(m_viewMenu->actions().size() - 2), dock->toggleViewAction());
    RegisteredView map;
    map.name = QStringLiteral("map");
    map.refresh = [this] { m_mapDock->refresh(); };
    map.reset = [this] { m_mapDock->resetView(); };
    registerView(std::move(map));
    fitToScreen(); // the map dock changed what fits
}

void MainWindow::fitToScreen()
{
    const QScreen *s = screen() ? screen() : QGuiApplication::primaryScreen();
    fitTo(s ? s->availableGeometry() : QRect(0, 0, 1400, 900));
}

void MainWindow::fitTo(const QRect &avail)
{
    // 1400 x 900 where it fits; on a smaller screen (a 1366 x 768 laptop) the available area less
    // the window frame, placed inside it.
    const QSize frame(24, 48); // title bar and borders the window manager adds
    const QSize size = QSize(1400, 900).boundedTo(avail.size() - frame).expandedTo(minimumSizeHint());
    resize(size);
    move(avail.topLeft() + QPoint(std::max(0, (avail.width() - size.width()) / 2),
                                  std::max(0, (avail.height() - size.height() - frame.height()) / 2)));
    arrangeDocks(size);
}

void MainWindow::arrangeDocks(const QSize &size)
{
    // Shares of the width: the plots keep the middle, the map (when shown) gets the most of the
    // right-hand side. The docks' own minimums (kDockMinWidth) bound them from below.
    const auto dock = [this](const char *name) { return findChild<QDockWidget *>(QLatin1String(name)); };
    QDockWidget *connection = dock("connectionDock"), *params = dock("parametersDock"), *ifDock = dock("ifDock"),
                *devices = dock("devicesDock");
    if (!connection || !params || !ifDock || !devices)
        return;
    const int w = size.width(), h = size.height();
    const int left = std::clamp(w * 26 / 100, 330, 400);
    const int right = std::clamp(w * (m_mapDock ? 29 : 25) / 100, 260, m_mapDock ? 520 : 380);
    resizeDocks({connection, ifDock}, {left, right}, Qt::Horizontal);
    // Connection: its state and server at a glance; the parameters scroll below it.
    resizeDocks({connection, params}, {std::max(190, h * 32 / 100), h * 68 / 100}, Qt::Vertical);
    // The IF plot above, devices and recording below (with the map they are all its tabs).
    if (!m_mapDock)
        resizeDocks({ifDock, devices}, {h * 55 / 100, h * 45 / 100}, Qt::Vertical);
}

void MainWindow::showReplaySource()
{
    m_replayPanel->refresh();
    m_connectionStack->setCurrentWidget(m_replayPanel);
}

bool MainWindow::showsReplay() const
{
    return m_connectionStack->currentWidget() == m_replayPanel;
}

} // namespace radar::workbench
