#include "ifplot.h"

#include "livedata.h"
#include "physics.h"

namespace radar::widgets {
namespace {
// More marks than this would hide the signal; the shading then stays on the first ramps only.
constexpr int kMaxRampMarks = 64;
}

IfPlot::IfPlot(LiveData *data, QWidget *parent)
    : PlotBase(parent)
    , m_data(data)
{
    addGraph();
    graph(0)->setPen(QPen(QColor(20, 90, 170), 1));
    graph(0)->setName(tr("IF signal"));
    xAxis->setLabel(tr("Time (ms)"));
    yAxis->setLabel(tr("ADC code"));
    resetView();
}

void IfPlot::resetView()
{
    const double captureMs = m_data->derived().captureS * 1e3;
    xAxis->setRange(0, captureMs > 0 ? captureMs : 4.0);
    yAxis->setRange(-kAdcFullScaleCode, kAdcFullScaleCode);
}

void IfPlot::clearItems()
{
    for (auto *line : m_rampLines)
        removeItem(line);
    for (auto *rect : m_transitions)
        removeItem(rect);
    m_rampLines.clear();
    m_transitions.clear();
}

void IfPlot::rebuildConfiguration()
{
    clearItems();
    const DerivedParams &d = m_data->derived();
    if (d.sampleRateHz <= 0 || d.samplesPerRamp <= 0)
        return;
    const double msPerSample = 1e3 / d.sampleRateHz;
    const int ramps = std::min(kMaxRampMarks, static_cast<int>(std::ceil(d.rampsPerCapture)));
    const QColor shade(230, 120, 40, 60);
    for (int k = 0; k < ramps; ++k) {
        const double start = k * d.samplesPerRamp * msPerSample;
        if (k > 0) {
            auto *line = new QCPItemStraightLine(this);
            line->point1->setCoords(start, 0);
            line->point2->setCoords(start, 1);
            line->setPen(QPen(QColor(120, 120, 120), 1, Qt::DashLine));
            m_rampLines.push_back(line);
        }
        if (d.transitionSamples > 0) {
            auto *rect = new QCPItemRect(this);
            rect->topLeft->setTypeY(QCPItemPosition::ptAxisRectRatio);
            rect->bottomRight->setTypeY(QCPItemPosition::ptAxisRectRatio);
            rect->topLeft->setCoords(start, 0);
            rect->bottomRight->setCoords(start + d.transitionSamples * msPerSample, 1);
            rect->setPen(Qt::NoPen);
            rect->setBrush(shade);
            m_transitions.push_back(rect);
        }
    }
    resetView();
}

void IfPlot::refresh()
{
    if (m_data->configRevision() != m_shownConfig) {
        m_shownConfig = m_data->configRevision();
        rebuildConfiguration();
    }
    if (m_data->revision() == m_shownRevision)
        return;
    m_shownRevision = m_data->revision();
    const auto &codes = m_data->newestFrame().ifCodes;
    const double fs = m_data->derived().sampleRateHz;
    const double msPerSample = fs > 0 ? 1e3 / fs : 1.0;
    m_points.resize(static_cast<int>(codes.size()));
    for (int i = 0; i < m_points.size(); ++i)
        m_points[i] = QCPGraphData(i * msPerSample, codes[static_cast<std::size_t>(i)]);
    graph(0)->data()->set(m_points, true);
    replot(rpQueuedReplot);
}

} // namespace radar::widgets
