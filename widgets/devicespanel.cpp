#include "devicespanel.h"

#include "compassheading.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace radar::widgets {
namespace {
QDoubleSpinBox *makeSpin(QWidget *parent, double lo, double hi, double value, const QString &suffix, int decimals = 1)
{
    auto *s = new QDoubleSpinBox(parent);
    s->setRange(lo, hi);
    s->setDecimals(decimals);
    s->setValue(value);
    s->setSuffix(suffix);
    return s;
}
QString num(double v, int d = 2) { return QString::number(v, 'f', d); }
} // namespace

DevicesPanel::DevicesPanel(QWidget *parent)
    : QWidget(parent)
    , m_pose(new QLabel(this))
    , m_result(new QLabel(this))
{
    m_pose->setWordWrap(true);
    m_result->setWordWrap(true);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto *poseBox = new QGroupBox(tr("Pose (newest frame)"), this);
    (new QVBoxLayout(poseBox))->addWidget(m_pose);
    layout->addWidget(poseBox);
    layout->addWidget(buildPanTilt());
    layout->addWidget(buildSweeper());
    layout->addWidget(buildStage());
    layout->addWidget(m_result);
    layout->addStretch(1);
    m_pose->setText(tr("no frame yet"));
}

QString DevicesPanel::panTiltCommand(double panDeg, double tiltDeg)
{
    return QStringLiteral("PTU:PAN %1;:PTU:TILT %2").arg(num(panDeg, 3), num(tiltDeg, 3));
}

QString DevicesPanel::sweeperScanCommand(double amplitudeDeg, double periodS)
{
    return QStringLiteral("SWE:SCAN %1,%2").arg(num(amplitudeDeg, 3), num(periodS, 3));
}

QWidget *DevicesPanel::buildPanTilt()
{
    auto *group = new QGroupBox(tr("Pan-tilt unit"), this);
    auto *grid = new QGridLayout(group);
    m_pan = makeSpin(group, -180, 180, 0, tr(" deg"));
    m_tilt = makeSpin(group, -90, 90, 0, tr(" deg"));
    m_step = makeSpin(group, 0.1, 45, 1, tr(" deg"));
    auto *go = new QPushButton(tr("Go to"), group);
    grid->addWidget(new QLabel(tr("Pan"), group), 0, 0);
    grid->addWidget(m_pan, 0, 1);
    grid->addWidget(new QLabel(tr("Tilt"), group), 1, 0);
    grid->addWidget(m_tilt, 1, 1);
    grid->addWidget(go, 0, 2, 2, 1);
    grid->addWidget(new QLabel(tr("Jog step"), group), 2, 0);
    grid->addWidget(m_step, 2, 1);
    auto *jogs = new QHBoxLayout;
    const struct { const char *text; double dp, dt; } moves[] = {
        {QT_TR_NOOP("Left"), -1, 0}, {QT_TR_NOOP("Right"), 1, 0}, {QT_TR_NOOP("Up"), 0, 1}, {QT_TR_NOOP("Down"), 0, -1}};
    for (const auto &m : moves) {
        auto *b = new QPushButton(tr(m.text), group);
        const double dp = m.dp, dt = m.dt;
        connect(b, &QPushButton::clicked, this, [this, dp, dt] { jog(dp, dt); });
        jogs->addWidget(b);
    }
    grid->addLayout(jogs, 3, 0, 1, 3);
    connect(go, &QPushButton::clicked, this, [this] { emit commandRequested(panTiltCommand(m_pan->value(), m_tilt->value())); });
    return group;
}

void DevicesPanel::jog(double dPan, double dTilt)
{
    m_pan->setValue(m_lastPan + dPan * m_step->value());
    m_tilt->setValue(m_lastTilt + dTilt * m_step->value());
    m_lastPan = m_pan->value();
    m_lastTilt = m_tilt->value();
    emit commandRequested(panTiltCommand(m_pan->value(), m_tilt->value()));
}

QWidget *DevicesPanel::buildSweeper()
{
    auto *group = new QGroupBox(tr("Sweeper"), this);
    auto *form = new QFormLayout(group);
    m_amplitude = makeSpin(group, 0.1, 180, 30, tr(" deg"));
    m_period = makeSpin(group, 0.1, 600, 4, tr(" s"));
    m_angle = makeSpin(group, -180, 180, 0, tr(" deg"));
    form->addRow(tr("Amplitude"), m_amplitude);
    form->addRow(tr("Period"), m_period);
    auto *row = new QHBoxLayout;
    auto *on = new QPushButton(tr("Scan on"), group);
    auto *off = new QPushButton(tr("Scan off"), group);
    row->addWidget(on);
    row->addWidget(off);
    form->addRow(QString(), row);
    auto *angleRow = new QHBoxLayout;
    auto *set = new QPushButton(tr("Set angle"), group);
    angleRow->addWidget(m_angle);
    angleRow->addWidget(set);
    form->addRow(tr("Angle"), angleRow);
    connect(on, &QPushButton::clicked, this, [this] { emit commandRequested(sweeperScanCommand(m_amplitude->value(), m_period->value())); });
    connect(off, &QPushButton::clicked, this, [this] { emit commandRequested(QStringLiteral("SWE:SCAN OFF")); });
    connect(set, &QPushButton::clicked, this, [this] { emit commandRequested(QStringLiteral("SWE:ANGL %1").arg(num(m_angle->value(), 3))); });
    return group;
}

QWidget *DevicesPanel::buildStage()
{
    auto *group = new QGroupBox(tr("Linear stage"), this);
    auto *row = new QHBoxLayout(group);
    m_stage = makeSpin(group, -10, 10, 0, tr(" m"), 4);
    m_stage->setSingleStep(0.001);
    auto *move = new QPushButton(tr("Move"), group);
    row->addWidget(new QLabel(tr("Position"), group));
    row->addWidget(m_stage, 1);
    row->addWidget(move);
    connect(move, &QPushButton::clicked, this, [this] { emit commandRequested(QStringLiteral("STAG:POS %1").arg(num(m_stage->value(), 4))); });
    return group;
}

void DevicesPanel::showFrame(const Frame &f)
{
    QString pose = f.pose.known() ? tr("x %1 m, y %2 m, z %3 m, heading %4 deg")
                                        .arg(num(f.pose.x), num(f.pose.y), num(f.pose.z), num(compassHeadingDeg(f.pose.headingDeg), 1))
                                  : tr("pose unknown");
    m_pose->setText(pose + QLatin1Char('\n') + tr("pan %1 deg, tilt %2 deg, sweeper %3 deg")
                                                   .arg(num(f.panDeg, 1), num(f.tiltDeg, 1), num(f.sweeperDeg, 1)));
    m_lastPan = f.panDeg;
    m_lastTilt = f.tiltDeg;
}

QString DevicesPanel::poseText() const { return m_pose->text(); }

void DevicesPanel::showResult(const QString &text, bool ok)
{
    m_result->setText(text);
    m_result->setStyleSheet(ok ? QString() : QStringLiteral("color: #b00000;"));
}

} // namespace radar::widgets
