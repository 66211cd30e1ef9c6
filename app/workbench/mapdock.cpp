#include "mapdock.h"

#include "mapfeeder.h"
#include "mapparamsdialog.h"
#include "session.h"

#include "compassheading.h"
#include "livedata.h"
#include "mapview.h"
#include "steadylabel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

#include <cmath>

namespace radar::workbench {
namespace {
// The algorithms this build's engine knows, in the order offered.
QList<mapping::Algorithm> knownAlgorithms()
{
    QList<mapping::Algorithm> out;
    for (const char *name : {"radar", "logodds", "focused"})
        if (auto a = mapping::parseAlgorithm(name))
            out << *a;
    return out;
}

QString algorithmLabel(mapping::Algorithm a)
{
    const std::string_view name = mapping::toString(a);
    if (name == "radar")
        return MapDock::tr("radar (thesis)");
    if (name == "logodds")
        return MapDock::tr("log-odds (baseline)");
    if (name == "focused")
        return MapDock::tr("focused");
    return QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
}
} // namespace

MapDock::MapDock(Session *session, MapFeeder *feeder, QWidget *parent)
    : QWidget(parent)
    , m_session(session)
    , m_feeder(feeder)
{
    setObjectName(QStringLiteral("mapDockContent"));
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    m_view = new widgets::MapView(this);
    m_view->setObjectName(QStringLiteral("mapView"));
    m_view->setMinimumSize(240, 180);
    // The host's display timer drives the view (RegisteredView::refresh): one 60 Hz clock.
    m_view->setAutoRefresh(false);
    layout->addWidget(m_view, 1);
    buildControls();
    connect(feeder, &MapFeeder::mapperChanged, this, &MapDock::mapperChanged);
    mapperChanged();
    refresh();
}

void MapDock::buildControls()
{
    auto *grid = new QGridLayout;
    m_startDrive = new QPushButton(tr("Start drive"), this);
    m_startDrive->setToolTip(tr("Drive the simulated scene's trajectory (SIMulation:DRIVe ON)"));
    m_stopDrive = new QPushButton(tr("Stop drive"), this);
    m_pause = new QCheckBox(tr("Pause mapping"), this);
    m_pause->setToolTip(tr("Frames that arrive while paused are not mapped"));
    m_reset = new QPushButton(tr("Reset map"), this);
    m_algorithm = new QComboBox(this);
    for (mapping::Algorithm a : knownAlgorithms())
        m_algorithm->addItem(algorithmLabel(a), static_cast<int>(a));
    m_algorithm->setToolTip(tr("Mapping algorithm; changing it re-maps the frames so far"));
    m_params = new QPushButton(tr("Parameters…"), this);
    m_remap = new QPushButton(tr("Re-map"), this);
    m_remap->setToolTip(tr("Map the frames so far again with the current algorithm and parameters"));
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 1000);
    m_progress->setTextVisible(true);
    m_progress->setMaximumHeight(16);
    m_progress->hide();
    m_health = new widgets::SteadyLabel(this);
    m_pose = new widgets::SteadyLabel(this);
    m_counts = new widgets::SteadyLabel(this);
    m_counts->setObjectName(QStringLiteral("mapCounts"));

    // Three columns: the dock stays usable at a third of a 1280-pixel screen.
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setHorizontalSpacing(4);
    grid->setVerticalSpacing(2);
    grid->addWidget(m_startDrive, 0, 0);
    grid->addWidget(m_stopDrive, 0, 1);
    grid->addWidget(m_reset, 0, 2);
    grid->addWidget(m_algorithm, 1, 0);
    grid->addWidget(m_params, 1, 1);
    grid->addWidget(m_remap, 1, 2);
    grid->addWidget(m_pause, 2, 0);
    grid->addWidget(m_progress, 2, 1, 1, 2);
    grid->addWidget(m_health, 3, 0, 1, 3);
    grid->addWidget(m_pose, 4, 0, 1, 3);
    grid->addWidget(m_counts, 5, 0, 1, 3);
    for (int c = 0; c < 3; ++c)
        grid->setColumnStretch(c, 1);
    for (QWidget *w : std::initializer_list<QWidget *>{m_startDrive, m_stopDrive, m_reset, m_algorithm, m_params, m_remap})
        w->setMinimumWidth(0);
    m_algorithm->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_algorithm->setMinimumContentsLength(8);
    static_cast<QVBoxLayout *>(layout())->addLayout(grid);

    connect(m_startDrive, &QPushButton::clicked, this, [this] { m_session->setDrive(true); });
    connect(m_stopDrive, &QPushButton::clicked, this, [this] { m_session->setDrive(false); });
    connect(m_pause, &QCheckBox::toggled, m_feeder, &MapFeeder::setPaused);
    connect(m_reset, &QPushButton::clicked, m_feeder, &MapFeeder::reset);
    connect(m_remap, &QPushButton::clicked, m_feeder, &MapFeeder::remap);
    connect(m_params, &QPushButton::clicked, this, &MapDock::editParameters);
    connect(m_algorithm, &QComboBox::activated, this, &MapDock::chooseAlgorithm);
    // The drive is a command to a connected simulator: during a replay or while disconnected
    // the buttons would only earn a "not connected" message.
    connect(m_session->client(), &client::RadarClient::stateChanged, this, &MapDock::updateDriveButtons);
    updateDriveButtons();
}

void MapDock::updateDriveButtons()
{
    const bool connected = m_session->client()->state() == client::RadarClient::State::Connected;
    m_startDrive->setEnabled(connected);
    m_stopDrive->setEnabled(connected);
}

bool MapDock::driveButtonsEnabled() const
{
    return m_startDrive->isEnabled() && m_stopDrive->isEnabled();
}

void MapDock::chooseAlgorithm(int index)
{
    MapFeeder::Settings s = m_feeder->settings();
    s.algorithm = static_cast<mapping::Algorithm>(m_algorithm->itemData(index).toInt());
    QString error;
    if (m_feeder->setSettings(s, error))
        m_feeder->remap();
}

void MapDock::editParameters()
{
    const MapFeeder::Settings before = m_feeder->settings();
    MapParamsDialog dialog(before.params, this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    MapFeeder::Settings s = before;
    s.params = dialog.params();
    // Range limits typed in replace the configuration's band edges; left alone, they follow it.
    if (s.params.rangeMinM != before.params.rangeMinM || s.params.rangeMaxM != before.params.rangeMaxM)
        s.rangesFromDerived = false;
    QString error;
    if (m_feeder->setSettings(s, error))
        m_feeder->remap();
}

void MapDock::mapperChanged()
{
    m_view->setMapper(m_feeder->mapper());
    m_counts->releaseHeight(); // a new map's counts start short again
    m_textClock.invalidate();
    // The view follows in refresh(); the algorithm box shows what the engine runs.
    if (auto mapper = m_feeder->mapper()) {
        const int i = m_algorithm->findData(static_cast<int>(mapper->algorithm()));
        if (i >= 0)
            m_algorithm->setCurrentIndex(i);
    }
}

QString MapDock::healthText() const
{
    const PoseHealth &h = m_feeder->poseHealth();
    switch (h.state(PoseHealth::nowMs())) {
    case PoseHealth::State::Fresh: return tr("Pose: fresh");
    case PoseHealth::State::Stale: return tr("Pose: stale (no new pose for %1 s)").arg(QLocale().toString(h.ageMs(PoseHealth::nowMs()) / 1000.0, 'f', 1));
    case PoseHealth::State::Unknown: break;
    }
    return tr("Pose: unknown (the frames carry no usable pose)");
}

QString MapDock::countsText() const
{
    const MapFeeder::Counters c = m_feeder->counters();
    const QLocale l;
    QString text = tr("%1 frames mapped, %2 without a usable pose (not mapped)").arg(l.toString(qulonglong(c.mapped)), l.toString(qulonglong(c.noPose)));
    if (c.rejected > 0)
        text += tr(", %1 refused").arg(l.toString(qulonglong(c.rejected)));
    if (c.paused > 0)
        text += tr(", %1 while paused").arg(l.toString(qulonglong(c.paused)));
    if (c.queued > 0)
        text += tr(", %1 waiting").arg(l.toString(qulonglong(c.queued)));
    return text;
}

void MapDock::refresh()
{
    const PoseHealth::State state = m_feeder->poseHealth().state(PoseHealth::nowMs());
    // The view follows every tick; the texts a few times a second, which is as fast as they can
    // be read, and each new text costs the dock (and the window around it) a layout pass.
    if (!m_textClock.isValid() || m_textClock.elapsed() >= kTextIntervalMs || state != m_shownState) {
        m_textClock.start();
        m_shownState = state;
        updateTexts(state);
    }
    updateRobot();
    m_view->refresh();
    const MapFeeder::Counters c = m_feeder->counters();
    const bool remapping = c.remapTotal > 0 && c.remapDone < c.remapTotal;
    m_progress->setVisible(remapping);
    if (remapping) {
        m_progress->setValue(static_cast<int>(1000.0 * c.remapDone / c.remapTotal));
        m_progress->setFormat(tr("Re-mapping %1 of %2 frames").arg(c.remapDone).arg(c.remapTotal));
    }
    m_remap->setEnabled(!remapping);
}

void MapDock::updateTexts(PoseHealth::State state)
{
    const PoseHealth &h = m_feeder->poseHealth();
    static const char *colours[] = {"#808080", "#1a7f1a", "#c07000"}; // unknown, fresh, stale
    m_health->setText(QStringLiteral("<span style=\"color:%1\">&#9679;</span> %2")
                          .arg(QLatin1String(colours[static_cast<int>(state)]), healthText().toHtmlEscaped()));
    if (state != PoseHealth::State::Unknown) {
        const Pose &p = h.lastPose();
        const QLocale l;
        m_pose->setText(tr("x %1 m, y %2 m, heading %3°, sweeper %4°, pan %5°")
                            .arg(l.toString(p.x, 'f', 2), l.toString(p.y, 'f', 2), l.toString(widgets::compassHeadingDeg(p.headingDeg), 'f', 1),
                                 l.toString(h.lastSweeperDeg(), 'f', 1), l.toString(h.lastPanDeg(), 'f', 1)));
    } else {
        m_pose->setText(QString());
    }
    m_counts->setText(countsText());
}

void MapDock::resetView()
{
    m_view->fitToMap();
}

void MapDock::updateRobot()
{
    const PoseHealth &h = m_feeder->poseHealth();
    widgets::MapRobot robot;
    robot.valid = h.state(PoseHealth::nowMs()) != PoseHealth::State::Unknown;
    if (robot.valid) {
        const Pose &p = h.lastPose();
        const mapping::MappingParams params = m_feeder->effectiveParams();
        robot.x = p.x;
        robot.y = p.y;
        robot.headingDeg = p.headingDeg;
        robot.beamHeadingDeg = double(p.headingDeg) + h.lastSweeperDeg() + h.lastPanDeg();
        robot.beamWidthDeg = params.beamWidthDeg;
        robot.rangeM = params.rangeMaxM; // the configuration's band edge, not a constant
    }
    m_view->setRobot(robot);
    std::vector<double> ranges;
    for (const Target &t : m_session->data()->targets())
        ranges.push_back(t.rangeM);
    m_view->setTargetRanges(ranges);
}

} // namespace radar::workbench
