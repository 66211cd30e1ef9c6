// MainWindow's menus, shortcuts, settings and dialogs (split from mainwindow.cpp).
#include "mainwindow.h"

#include "aboutdialog.h"
#include "characterizemenu.h"
#include "rangecalibrationcontrol.h"
#include "session.h"

#include "configjson.h"

#include "connectionpanel.h"
#include "livedata.h"
#include "profileview.h"
#include "waterfallview.h"
#include "waterfallwidget.h"
#include "ifplot.h"

#include <QActionGroup>
#include <QApplication>
#include <QDesktopServices>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QProcess>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QUrl>

namespace radar::workbench {

void MainWindow::buildMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Quit"), QKeySequence(Qt::CTRL | Qt::Key_Q), this, &QWidget::close);

    QMenu *radar = menuBar()->addMenu(tr("&Radar"));
    radar->addAction(tr("&Reconnect"), QKeySequence(Qt::CTRL | Qt::Key_K), this, [this] {
        auto *m = m_session->connection();
        m->connectTo(m->host(), m->port(), QString());
    });
    radar->addAction(tr("&Disconnect"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_K), m_session->connection(),
                     &widgets::ConnectionModel::disconnectFrom);
    radar->addSeparator();
    radar->addAction(tr("Request &lock"), QKeySequence(Qt::CTRL | Qt::Key_L), m_session->client(), &client::RadarClient::requestLock);
    radar->addAction(tr("Re&lease lock"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_L), m_session->client(),
                     &client::RadarClient::releaseLock);

    m_viewMenu = menuBar()->addMenu(tr("&View"));
    QAction *pause = m_viewMenu->addAction(tr("&Pause waterfall"));
    pause->setShortcut(QKeySequence(Qt::Key_P));
    pause->setCheckable(true);
    connect(pause, &QAction::toggled, m_waterfall, &widgets::WaterfallView::setPaused);
    m_viewMenu->addAction(tr("Reset &holds"), QKeySequence(Qt::Key_H), this, [this] { m_session->data()->traces().resetHolds(); });
    m_viewMenu->addAction(tr("Reset plot &views"), QKeySequence(Qt::CTRL | Qt::Key_0), this, [this] {
        for (const RegisteredView &v : m_views)
            if (v.reset)
                v.reset();
    });
    m_viewMenu->addSeparator();
    for (QDockWidget *dock : findChildren<QDockWidget *>())
        m_viewMenu->addAction(dock->toggleViewAction());
    m_viewMenu->addSeparator();
    buildLanguageMenu(m_viewMenu->addMenu(tr("&Language")));

    radar::wizards::installCharacterizeMenu(this, m_session->client(), m_session->embedded());
    // The menu just added: its range calibration entries, applied to the live targets.
    auto *calibration = new RangeCalibrationControl(m_session->data(), m_session->map(), statusBar(), this);
    calibration->addActions(menuBar()->actions().constLast()->menu());
    connect(m_session, &Session::serverConfigChanged, calibration,
            [calibration](const RadarConfig &c, quint32, const DerivedParams &) { calibration->setRadarConfig(toJson(c)); });
    if (m_session->serverConfig())
        calibration->setRadarConfig(toJson(*m_session->serverConfig()));
    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&User guide"), QKeySequence(Qt::Key_F1), this, &MainWindow::showGuide);
    help->addAction(tr("&About"), this, &MainWindow::showAbout);
}

void MainWindow::buildLanguageMenu(QMenu *menu)
{
    auto *group = new QActionGroup(menu);
    const QString current = QSettings().value(QStringLiteral("language")).toString();
    const struct { const char *code; QString name; } languages[] = {{"en", QStringLiteral("English")},
                                                                    {"cs", QStringLiteral("Čeština")}};
    for (const auto &l : languages) {
        QAction *a = menu->addAction(l.name);
        a->setCheckable(true);
        a->setChecked(current == QLatin1String(l.code));
        group->addAction(a);
        const QString code = QLatin1String(l.code);
        connect(a, &QAction::triggered, this, [this, code] {
            QSettings().setValue(QStringLiteral("language"), code);
            // Widgets take their texts when built: a restart is the honest way to switch.
            const auto answer = QMessageBox::question(this, tr("Language"),
                                                      tr("The language changes when the workbench starts. Restart it now?"));
            if (answer != QMessageBox::Yes) {
                statusBar()->showMessage(tr("The language changes at the next start of the workbench."), 8000);
                return;
            }
            QStringList args = QCoreApplication::arguments().mid(1);
            const int lang = args.indexOf(QStringLiteral("--lang"));
            if (lang >= 0)
                args.remove(lang, std::min<qsizetype>(2, args.size() - lang));
            close(); // saves the layout first
            QProcess::startDetached(QCoreApplication::applicationFilePath(), args);
            QCoreApplication::quit();
        });
    }
}

void MainWindow::saveSettings()
{
    QSettings s;
    s.setValue(QStringLiteral("window/geometry"), saveGeometry());
    s.setValue(QStringLiteral("window/state"), saveState());
    if (auto *splitter = findChild<QSplitter *>(QStringLiteral("plotSplitter")))
        s.setValue(QStringLiteral("window/splitter"), splitter->saveState());
    for (const RegisteredView &v : m_views) {
        if (!v.save)
            continue;
        s.beginGroup(v.name);
        v.save(s);
        s.endGroup();
    }
}

void MainWindow::loadViewSettings()
{
    QSettings s;
    for (const RegisteredView &v : m_views) {
        if (!v.load)
            continue;
        s.beginGroup(v.name);
        v.load(s);
        s.endGroup();
    }
}

void MainWindow::restoreLayout()
{
    QSettings s;
    restoreGeometry(s.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(s.value(QStringLiteral("window/state")).toByteArray());
    if (auto *splitter = findChild<QSplitter *>(QStringLiteral("plotSplitter")))
        splitter->restoreState(s.value(QStringLiteral("window/splitter")).toByteArray());
}

void MainWindow::showAbout()
{
    AboutDialog dialog(m_session->client()->identity(), this);
    dialog.exec();
}

void MainWindow::showGuide()
{
    const QString app = QCoreApplication::applicationDirPath();
    // The build tree, an installed tree (cmake --install, the Debian package), the source tree.
    for (const QString &candidate : {app + "/../docs/user-guide.md", app + "/../../docs/user-guide.md",
                                     app + "/../share/doc/radar-workbench/user-guide.md",
                                     QStringLiteral(RADAR_WORKBENCH_SOURCE_DIR "/docs/user-guide.md")}) {
        if (QFileInfo(candidate).isReadable()) {
            if (!QDesktopServices::openUrl(QUrl::fromLocalFile(QDir::cleanPath(candidate))))
                QMessageBox::information(this, tr("User guide"), tr("The user guide is %1").arg(QDir::cleanPath(candidate)));
            return;
        }
    }
    QMessageBox::information(this, tr("User guide"), tr("The user guide (docs/user-guide.md) is not installed here."));
}

} // namespace radar::workbench
