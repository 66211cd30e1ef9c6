#include "waterfallview.h"

#include "flowlayout.h"

#include "livedata.h"
#include "waterfallwidget.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

namespace radar::widgets {

WaterfallView::WaterfallView(LiveData *data, QWidget *parent)
    : QWidget(parent)
    , m_data(data)
    , m_widget(new WaterfallWidget(data, this))
    , m_colorMap(new QComboBox(this))
    , m_shared(new QCheckBox(tr("Levels of the profile"), this))
    , m_low(new QDoubleSpinBox(this))
    , m_high(new QDoubleSpinBox(this))
    , m_history(new QSpinBox(this))
    , m_pause(new QPushButton(tr("Pause"), this))
    , m_readout(new QLabel(this))
{
    m_colorMap->addItems(colorMapNames());
    m_colorMap->setToolTip(tr("Colour map"));
    for (auto *spin : {m_low, m_high}) {
        spin->setRange(-200.0, 50.0);
        spin->setSuffix(tr(" dB"));
    }
    m_low->setValue(-90.0);
    m_high->setValue(-10.0);
    m_low->setToolTip(tr("Level shown in the lowest colour"));
    m_high->setToolTip(tr("Level shown in the highest colour"));
    m_history->setRange(WaterfallBuffer::kMinHistory, WaterfallBuffer::kMaxHistory);
    m_history->setSingleStep(250);
    m_history->setValue(data->waterfall().history());
    m_history->setSuffix(tr(" rows"));
    m_history->setToolTip(tr("History length: one row per frame"));
    m_pause->setCheckable(true);
    m_pause->setToolTip(tr("Freeze the waterfall (frames are still counted and processed)"));

    // Wrapped on a narrow screen (FlowLayout), "from ... to ..." kept together.
    auto *controls = new FlowLayout(4);
    controls->addWidget(m_colorMap);
    controls->addWidget(m_shared);
    auto *range = new QWidget(this);
    auto *rangeRow = new QHBoxLayout(range);
    rangeRow->setContentsMargins(0, 0, 0, 0);
    rangeRow->setSpacing(2);
    rangeRow->addWidget(m_low);
    rangeRow->addWidget(new QLabel(tr("to"), this));
    rangeRow->addWidget(m_high);
    controls->addWidget(range);
    controls->addWidget(m_history);
    controls->addWidget(m_pause);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addLayout(controls);
    layout->addWidget(m_widget, 1);
    layout->addWidget(m_readout);
    m_readout->setWordWrap(true);
    m_readout->setText(tr("Move the mouse over the waterfall for range, time and level."));

    connect(m_colorMap, &QComboBox::currentIndexChanged, this,
            [this](int i) { m_data->waterfall().setColorMap(static_cast<ColorMapKind>(std::clamp(i, 0, 2))); m_widget->update(); });
    connect(m_shared, &QCheckBox::toggled, this, &WaterfallView::levelsChanged);
    connect(m_low, &QDoubleSpinBox::valueChanged, this, &WaterfallView::levelsChanged);
    connect(m_high, &QDoubleSpinBox::valueChanged, this, &WaterfallView::levelsChanged);
    connect(m_history, &QSpinBox::editingFinished, this, [this] {
        if (m_history->value() != m_data->waterfall().history())
            m_data->waterfall().setHistory(m_history->value());
        m_widget->update();
    });
    connect(m_pause, &QPushButton::toggled, this, &WaterfallView::setPaused);
    connect(m_widget, &WaterfallWidget::readoutChanged, this, [this](const QString &t) {
        if (!t.isEmpty())
            m_readout->setText(t);
    });
    levelsChanged();
}

void WaterfallView::levelsChanged()
{
    const bool shared = m_shared->isChecked();
    m_low->setEnabled(!shared);
    m_high->setEnabled(!shared);
    double low = m_low->value(), high = m_high->value();
    if (shared) {
        low = m_profile.referenceDb - m_profile.dynamicRangeDb;
        high = m_profile.referenceDb;
    }
    if (high <= low) {
        m_readout->setText(tr("The top level must be above the bottom level; the colours keep %1 to %2 dB")
                               .arg(m_data->waterfall().lowDb())
                               .arg(m_data->waterfall().highDb()));
        return;
    }
    m_data->waterfall().setLevels(static_cast<float>(low), static_cast<float>(high));
    m_widget->update();
}

void WaterfallView::setProfileDisplay(const ProfileDisplay &display)
{
    m_profile = display;
    if (m_shared->isChecked())
        levelsChanged();
}

void WaterfallView::setHistory(int rows)
{
    m_history->setValue(rows);
    m_data->waterfall().setHistory(m_history->value());
}

void WaterfallView::setColorMap(int index) { m_colorMap->setCurrentIndex(index); }

void WaterfallView::setPaused(bool paused)
{
    const QSignalBlocker block(m_pause);
    m_pause->setChecked(paused);
    m_pause->setText(paused ? tr("Resume") : tr("Pause"));
    m_data->setWaterfallPaused(paused);
}

bool WaterfallView::paused() const { return m_data->waterfallPaused(); }
int WaterfallView::history() const { return m_data->waterfall().history(); }
int WaterfallView::colorMapIndex() const { return m_colorMap->currentIndex(); }

} // namespace radar::widgets
