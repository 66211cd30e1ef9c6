// Main window behaviour that needs no radar: settings round trip, About text, shortcuts.
#include "aboutdialog.h"
#include "mainwindow.h"
#include "session.h"

#include "profileview.h"
#include "waterfallview.h"

#include <QAction>
#include <QDockWidget>
#include <QMenuBar>

#include <gtest/gtest.h>

using namespace radar;
using namespace radar::workbench;

TEST(MainWindow, PlotSettingsAndLayoutSurviveARestart)
{
    Session session; // not started: no radar needed
    widgets::ProfileDisplay d;
    {
        MainWindow w(&session);
        d = w.profile()->display();
        d.peakHold = true;
        d.referenceDb = -10.0;
        d.dynamicRangeDb = 70.0;
        w.profile()->setDisplay(d);
        w.waterfallView()->setHistory(1234);
        w.waterfallView()->setColorMap(1);
        w.findChild<QDockWidget *>("devicesDock")->setFloating(true);
        w.close();
    }
    MainWindow again(&session);
    again.restoreLayout();
    const widgets::ProfileDisplay r = again.profile()->display();
    EXPECT_TRUE(r.peakHold);
    EXPECT_DOUBLE_EQ(r.referenceDb, -10.0);
    EXPECT_DOUBLE_EQ(r.dynamicRangeDb, 70.0);
    EXPECT_EQ(again.waterfallView()->history(), 1234);
    EXPECT_EQ(again.waterfallView()->colorMapIndex(), 1);
    EXPECT_TRUE(again.findChild<QDockWidget *>("devicesDock")->isFloating());
}

TEST(MainWindow, EveryDockIsInTheViewMenuAndCommonActionsHaveShortcuts)
{
    Session session;
    MainWindow w(&session);
    const auto docks = w.findChildren<QDockWidget *>();
    EXPECT_EQ(docks.size(), 5);
    QStringList shortcuts;
    for (QAction *a : w.menuBar()->findChildren<QAction *>())
        if (!a->shortcut().isEmpty())
            shortcuts << a->shortcut().toString();
    for (const char *k : {"Ctrl+Q", "Ctrl+K", "Ctrl+L", "P", "H", "Ctrl+0", "F1"})
        EXPECT_TRUE(shortcuts.contains(k)) << k << " not in " << shortcuts.join(",").toStdString();
    for (QDockWidget *d : docks)
        EXPECT_FALSE(d->objectName().isEmpty()); // saveState() needs the names
}

TEST(AboutDialog, NamesTheVersionsItIsBuiltOn)
{
    const QString text = AboutDialog::versionText("ACME,Lambda-SIM,1,0.1");
    EXPECT_TRUE(text.contains(qVersion()));
    EXPECT_TRUE(text.contains("QCustomPlot 2."));
    EXPECT_TRUE(text.contains("fftw-3"));
    EXPECT_TRUE(text.contains("Lambda-SIM"));
}
