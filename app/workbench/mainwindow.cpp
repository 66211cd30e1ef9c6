#include "mainwindow.h"

#include "recording.h"
#include "replaycontroller.h"
#include "replaypanel.h"
#include "session.h"
#include "statusindicators.h"
#include "tokenprompt.h"

#include "connectionpanel.h"
#include "devicespanel.h"
#include "ifplot.h"
#include "livedata.h"
#include "parameterpanel.h"
#include "profileview.h"
#include "recordingpanel.h"
#include "waterfallview.h"
#include "waterfallwidget.h"

#include <QCloseEvent>
#include <QDockWidget>
#include <QLabel>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QStackedWidget>
#include <QStatusBar>
#include <QVBoxLayout>

namespace radar::workbench {
namespace {
// ~60 fps at most: the display rate never follows the data rate.
constexpr int kDisplayIntervalMs = 16;
constexpr int kStatusIntervalMs = 250;
} // namespace

MainWindow::MainWindow(Session *session, QWidget *parent)
    : QMainWindow(parent)
    , m_session(session)
{
    setWindowTitle(tr("Radar workbench"));
    setObjectName(QStringLiteral("MainWindow"));
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks | QMainWindow::AllowNestedDocks);
    buildCentral();
    buildDocks();
    registerPlotViews();
    buildMenus();
    m_status = new StatusIndicators(statusBar());
    m_status->setSource(session->sourceDescription());
    wireSession();
    wireRecording();
    loadViewSettings();
    m_display.setTimerType(Qt::PreciseTimer);
    connect(&m_display, &QTimer::timeout, this, &MainWindow::displayTick);
    connect(&m_statusTimer, &QTimer::timeout, this, &MainWindow::statusTick);
    m_display.start(kDisplayIntervalMs);
    m_statusTimer.start(kStatusIntervalMs);
    fitToScreen();
}

MainWindow::~MainWindow() = default;

void MainWindow::buildCentral()
{
    auto *central = new QWidget(this);
    auto *layout = new QVBoxLayout(central);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    m_banner = new QLabel(central);
    m_banner->setWordWrap(true);
    m_banner->setStyleSheet(QStringLiteral("background: #b00000; color: white; font-weight: bold; padding: 6px;"));
    m_banner->hide();
    layout->addWidget(m_banner);
    auto *splitter = new QSplitter(Qt::Vertical, central);
    splitter->setObjectName(QStringLiteral("plotSplitter"));
    m_profile = new widgets::ProfileView(m_session->data(), splitter);
    m_waterfall = new widgets::WaterfallView(m_session->data(), splitter);
    splitter->addWidget(m_profile);
    splitter->addWidget(m_waterfall);
    splitter->setStretchFactor(0, 1);
    splitter->setStretchFactor(1, 1);
    layout->addWidget(splitter, 1);
    setCentralWidget(central);
    connect(m_profile, &widgets::ProfileView::displayChanged, m_waterfall, &widgets::WaterfallView::setProfileDisplay);
}

QDockWidget *MainWindow::addDock(const QString &title, const QString &name, QWidget *content, Qt::DockWidgetArea area)
{
    auto *dock = new QDockWidget(title, this);
    dock->setObjectName(name); // saveState() needs stable names
    dock->setWidget(content);
    addDockWidget(area, dock);
    return dock;
}

namespace {
// Narrow enough that the left and right docks and the plots share a 1280-pixel screen; a
// panel wider than its dock scrolls instead of pushing the window off the screen.
constexpr int kDockMinWidth = 220;

QScrollArea *scrolled(QWidget *content, QWidget *parent)
{
    auto *scroll = new QScrollArea(parent);
    scroll->setWidget(content);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setMinimumWidth(kDockMinWidth);
    return scroll;
}
} // namespace

void MainWindow::buildDocks()
{
    m_connectionPanel = new widgets::ConnectionPanel(m_session->connection(), this);
    m_parameters = new widgets::ParameterPanel(this);
    m_ifPlot = new widgets::IfPlot(m_session->data(), this);
    m_ifPlot->setMinimumWidth(kDockMinWidth);
    m_devices = new widgets::DevicesPanel(this);
    m_recordingPanel = new widgets::RecordingPanel(this);

    // During a replay the dock says what is playing instead of offering a connection.
    m_connectionStack = new QStackedWidget(this);
    m_connectionStack->addWidget(m_connectionPanel);
    m_replayPanel = new ReplayPanel(m_session->replay(), this);
    m_connectionStack->addWidget(m_replayPanel);
    QDockWidget *connection = addDock(tr("Connection"), QStringLiteral("connectionDock"), scrolled(m_connectionStack, this),
                                      Qt::LeftDockWidgetArea);
    QDockWidget *params = addDock(tr("Parameters"), QStringLiteral("parametersDock"), scrolled(m_parameters, this), Qt::LeftDockWidgetArea);
    addDock(tr("IF signal"), QStringLiteral("ifDock"), m_ifPlot, Qt::RightDockWidgetArea);
    QDockWidget *devices = addDock(tr("Devices"), QStringLiteral("devicesDock"), scrolled(m_devices, this), Qt::RightDockWidgetArea);
    QDockWidget *record = addDock(tr("Recording"), QStringLiteral("recordingDock"), scrolled(m_recordingPanel, this), Qt::RightDockWidgetArea);
    tabifyDockWidget(devices, record);
    devices->raise();
    splitDockWidget(connection, params, Qt::Vertical);
}

void MainWindow::wireSession()
{
    Session *s = m_session;
    m_tokenPrompt = new TokenPrompt(s, this);
    connect(m_parameters, &widgets::ParameterPanel::applyRequested, s, &Session::apply);
    connect(s, &Session::applyFinished, m_parameters, &widgets::ParameterPanel::setServerAnswer);
    connect(s, &Session::serverConfigChanged, this, [this](const RadarConfig &c, quint32 id, const DerivedParams &) {
        m_parameters->setServerConfig(c, id);
    });
    connect(s->connection(), &widgets::ConnectionModel::changed, this, &MainWindow::connectionChanged);
    connect(m_connectionPanel, &widgets::ConnectionPanel::lockRequested, s->client(), &client::RadarClient::requestLock);
    connect(m_connectionPanel, &widgets::ConnectionPanel::lockReleased, s->client(), &client::RadarClient::releaseLock);
    connect(s->client(), &client::RadarClient::lockChanged, m_connectionPanel, &widgets::ConnectionPanel::setLockHeld);
    connect(m_devices, &widgets::DevicesPanel::commandRequested, s, &Session::sendDeviceCommand);
    connect(s, &Session::deviceCommandFinished, this, [this](bool ok, const QString &text) { m_devices->showResult(text, ok); });
    connect(s, &Session::message, this, [this](const QString &text) { statusBar()->showMessage(text, 8000); });
    const auto *m = s->connection();
    m_connectionPanel->setAddress(QStringLiteral("%1:%2").arg(m->host()).arg(m->port()));
    connectionChanged();
}

void MainWindow::wireRecording()
{
    Recording *rec = m_session->recording();
    connect(m_recordingPanel, &widgets::RecordingPanel::recordRequested, this, [this, rec](const QString &path) {
        QString error;
        if (!rec->start(path, m_session->client()->identity(), m_session->sourceDescription(), error))
            m_recordingPanel->setMessage(error, false);
        else
            m_recordingPanel->setMessage(tr("Recording to %1").arg(path), true);
    });
    connect(m_recordingPanel, &widgets::RecordingPanel::stopRequested, this, [this, rec] {
        rec->stop();
        m_recordingPanel->setMessage(tr("Recording saved: %1 (%2 frames)").arg(rec->path()).arg(rec->frames()), true);
    });
    connect(m_recordingPanel, &widgets::RecordingPanel::noteAdded, this, [this, rec](const QString &text) {
        QString error;
        if (rec->addNote(text, error))
            m_recordingPanel->setMessage(tr("Note added: %1").arg(text), true);
        else
            m_recordingPanel->setMessage(error, false);
    });
    ReplayController *replay = m_session->replay();
    connect(m_recordingPanel, &widgets::RecordingPanel::openReplayRequested, this, [this, replay](const QString &path) {
        QString error;
        if (!m_session->openReplay(path, error)) {
            m_recordingPanel->setMessage(error, false);
            return;
        }
        m_status->setSource(m_session->sourceDescription());
        showReplaySource();
        m_recordingPanel->setReplayAvailable(true, replay->positionText());
        m_recordingPanel->setPlaying(true);
    });
    connect(m_recordingPanel, &widgets::RecordingPanel::playRequested, replay, &ReplayController::setPlaying);
    connect(m_recordingPanel, &widgets::RecordingPanel::speedChanged, replay, &ReplayController::setSpeed);
    connect(m_recordingPanel, &widgets::RecordingPanel::loopChanged, replay, &ReplayController::setLoop);
    connect(m_recordingPanel, &widgets::RecordingPanel::seekRequested, replay, &ReplayController::seek);
    connect(replay, &ReplayController::progressed, m_recordingPanel, &widgets::RecordingPanel::setReplayPosition);
    connect(replay, &ReplayController::failed, this, [this](const QString &text) { m_recordingPanel->setMessage(text, false); });
    m_recordingPanel->setReplayAvailable(replay->isOpen(), replay->isOpen() ? replay->positionText()
                                                                            : tr("Open a recording to replay it here."));
    m_recordingPanel->setPlaying(replay->isOpen());
    if (replay->isOpen())
        showReplaySource();
}

void MainWindow::connectionChanged()
{
    const auto *m = m_session->connection();
    const QString banner = m->bannerText();
    m_banner->setText(banner);
    m_banner->setVisible(!banner.isEmpty());
    const bool connected = m->state() == widgets::LinkState::Connected;
    m_parameters->setConnected(connected);
    m_connectionPanel->setIdentity(connected ? m_session->client()->identity() : QString());
}

QString MainWindow::bannerText() const { return m_banner->isHidden() ? QString() : m_banner->text(); }

void MainWindow::displayTick()
{
    ++m_displayTicks;
    for (const RegisteredView &v : m_views)
        if (v.refresh)
            v.refresh();
    const widgets::LiveData *d = m_session->data();
    if (d->revision() != m_paintedRevision) {
        m_paintedRevision = d->revision();
        m_status->notePainted(d->newestFrame().tNs);
    } else {
        ++m_ticksWithoutNewFrames;
    }
}

void MainWindow::statusTick()
{
    const widgets::LiveData *d = m_session->data();
    const Recording *rec = m_session->recording();
    m_status->update(d->framesIngested(), d->framesMissed(), profilePaints(), d->configId(), rec->active(), rec->seconds());
    if (rec->active() || m_recordingPanel->isRecording())
        m_recordingPanel->setRecording(rec->active(), rec->seconds(), rec->frames());
    if (!rec->lastError().isEmpty() && !rec->active() && m_recordingPanel->isRecording())
        m_recordingPanel->setMessage(rec->lastError(), false);
    if (d->hasData())
        m_devices->showFrame(d->newestFrame());
    if (m_session->connection()->retrying())
        connectionChanged(); // the banner's attempt count moves on
}

std::uint64_t MainWindow::profilePaints() const { return m_profile->plot()->paintCount(); }
std::uint64_t MainWindow::waterfallPaints() const { return m_waterfall->waterfall()->paintCount(); }
std::uint64_t MainWindow::ifPaints() const { return m_ifPlot->paintCount(); }
std::uint64_t MainWindow::paintCount() const { return profilePaints() + waterfallPaints() + ifPaints(); }

void MainWindow::closeEvent(QCloseEvent *event)
{
    saveSettings();
    m_session->recording()->stop();
    event->accept();
}

} // namespace radar::workbench
