#include "profileview.h"

#include "flowlayout.h"
#include "livedata.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace radar::widgets {

ProfileView::ProfileView(LiveData *data, QWidget *parent)
    : QWidget(parent)
    , m_data(data)
    , m_plot(new ProfilePlot(data, this))
    , m_scale(new QComboBox(this))
    , m_average(new QCheckBox(tr("Average"), this))
    , m_tau(new QDoubleSpinBox(this))
    , m_peak(new QCheckBox(tr("Peak hold"), this))
    , m_decay(new QDoubleSpinBox(this))
    , m_min(new QCheckBox(tr("Min hold"), this))
    , m_reference(new QDoubleSpinBox(this))
    , m_dynamicRange(new QDoubleSpinBox(this))
    , m_readout(new QLabel(this))
{
    m_scale->addItems({tr("dB"), tr("Linear")});
    m_scale->setToolTip(tr("Level scale"));
    m_tau->setRange(0.0, 60.0);
    m_tau->setDecimals(2);
    m_tau->setSingleStep(0.1);
    m_tau->setValue(data->traces().averageTimeConstant());
    m_tau->setSuffix(tr(" s"));
    m_tau->setToolTip(tr("Averaging time constant: the same smoothing at any frame rate"));
    m_decay->setRange(0.0, 200.0);
    m_decay->setValue(data->traces().peakDecay());
    m_decay->setSuffix(tr(" dB/s"));
    m_decay->setToolTip(tr("Peak hold decay; 0 holds forever"));
    m_reference->setRange(-150.0, 50.0);
    m_reference->setValue(0.0);
    m_reference->setSuffix(tr(" dB"));
    m_reference->setToolTip(tr("Reference level: the top of the level axis"));
    m_dynamicRange->setRange(10.0, 200.0);
    m_dynamicRange->setValue(100.0);
    m_dynamicRange->setSuffix(tr(" dB"));
    m_dynamicRange->setToolTip(tr("Dynamic range shown below the reference level"));
    auto *resetHolds = new QPushButton(tr("Reset holds"), this);
    m_average->setChecked(true);

    // One flow of controls: one row where there is room, wrapped on a narrow screen, so the
    // plots never force a wide window.
    auto *controls = new FlowLayout(4);
    const auto addPair = [&](QWidget *a, QWidget *b) {
        auto *pair = new QWidget(this);
        auto *row = new QHBoxLayout(pair);
        row->setContentsMargins(0, 0, 0, 0);
        row->setSpacing(2);
        row->addWidget(a);
        row->addWidget(b);
        controls->addWidget(pair);
    };
    addPair(m_average, m_tau);
    addPair(m_peak, m_decay);
    controls->addWidget(m_min);
    controls->addWidget(resetHolds);
    controls->addWidget(m_scale);
    addPair(new QLabel(tr("Ref"), this), m_reference);
    addPair(new QLabel(tr("Range"), this), m_dynamicRange);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addLayout(controls);
    layout->addWidget(m_plot, 1);
    layout->addWidget(m_readout);
    m_readout->setWordWrap(true);
    m_readout->setText(tr("Move the mouse over the plot for a readout; A/B set markers, R resets the view."));

    for (auto *box : {m_average, m_peak, m_min})
        connect(box, &QCheckBox::toggled, this, &ProfileView::controlsChanged);
    for (auto *spin : {m_tau, m_decay, m_reference, m_dynamicRange})
        connect(spin, &QDoubleSpinBox::valueChanged, this, &ProfileView::controlsChanged);
    connect(m_scale, &QComboBox::currentIndexChanged, this, &ProfileView::controlsChanged);
    connect(resetHolds, &QPushButton::clicked, this, [this] { m_data->traces().resetHolds(); });
    connect(m_plot, &ProfilePlot::readoutChanged, m_readout, &QLabel::setText);
}

void ProfileView::controlsChanged()
{
    ProfileDisplay d;
    d.scale = m_scale->currentIndex() == 1 ? LevelScale::Linear : LevelScale::Db;
    d.average = m_average->isChecked();
    d.peakHold = m_peak->isChecked();
    d.minHold = m_min->isChecked();
    d.referenceDb = m_reference->value();
    d.dynamicRangeDb = m_dynamicRange->value();
    m_data->traces().setAverageTimeConstant(d.average ? m_tau->value() : 0.0);
    m_data->traces().setPeakDecay(m_decay->value());
    m_tau->setEnabled(d.average);
    m_decay->setEnabled(d.peakHold);
    m_plot->setDisplay(d);
    emit displayChanged(d);
}

void ProfileView::setDisplay(const ProfileDisplay &d)
{
    {
        const QSignalBlocker blockers[] = {QSignalBlocker(m_scale), QSignalBlocker(m_average), QSignalBlocker(m_peak),
                                           QSignalBlocker(m_min), QSignalBlocker(m_reference), QSignalBlocker(m_dynamicRange)};
        m_scale->setCurrentIndex(d.scale == LevelScale::Linear ? 1 : 0);
        m_average->setChecked(d.average);
        m_peak->setChecked(d.peakHold);
        m_min->setChecked(d.minHold);
        m_reference->setValue(d.referenceDb);
        m_dynamicRange->setValue(d.dynamicRangeDb);
    }
    controlsChanged();
}

} // namespace radar::widgets
