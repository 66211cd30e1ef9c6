#include "profileplot.h"

#include "livedata.h"

namespace radar::widgets {
namespace {
constexpr int kMaxLabels = 8;

QCPItemRect *makeShade(QCustomPlot *plot)
{
    auto *rect = new QCPItemRect(plot);
    rect->topLeft->setTypeY(QCPItemPosition::ptAxisRectRatio);
    rect->bottomRight->setTypeY(QCPItemPosition::ptAxisRectRatio);
    rect->setPen(Qt::NoPen);
    rect->setBrush(QColor(120, 120, 120, 45));
    rect->setLayer(QStringLiteral("background"));
    return rect;
}
} // namespace

ProfilePlot::ProfilePlot(LiveData *data, QWidget *parent)
    : PlotBase(parent)
    , m_data(data)
{
    m_min = addGraph();
    m_min->setPen(QPen(QColor(60, 160, 60), 1));
    m_min->setName(tr("Min hold"));
    m_peak = addGraph();
    m_peak->setPen(QPen(QColor(200, 60, 40), 1));
    m_peak->setName(tr("Peak hold"));
    m_live = addGraph();
    m_live->setPen(QPen(QColor(150, 170, 210), 1));
    m_live->setName(tr("Live"));
    m_average = addGraph();
    m_average->setPen(QPen(QColor(20, 60, 150), 2));
    m_average->setName(tr("Average"));
    m_detections = addGraph();
    m_detections->setLineStyle(QCPGraph::lsNone);
    m_detections->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssTriangleInverted, QColor(200, 0, 0), QColor(255, 80, 80), 9));
    m_detections->setName(tr("Detections"));
    for (int i = 0; i < kMaxLabels; ++i) {
        auto *label = new QCPItemText(this);
        label->setPositionAlignment(Qt::AlignHCenter | Qt::AlignBottom);
        label->setColor(QColor(160, 0, 0));
        label->setVisible(false);
        m_labels.push_back(label);
    }
    m_belowBand = makeShade(this);
    m_aboveBand = makeShade(this);
    for (auto *&line : m_markerLines) {
        line = new QCPItemStraightLine(this);
        line->setPen(QPen(QColor(140, 0, 160), 1, Qt::DashDotLine));
        line->setVisible(false);
    }
    m_readout = new QCPItemText(this);
    m_readout->position->setType(QCPItemPosition::ptAxisRectRatio);
    m_readout->position->setCoords(0.99, 0.02);
    m_readout->setPositionAlignment(Qt::AlignRight | Qt::AlignTop);
    m_readout->setTextAlignment(Qt::AlignRight);
    m_readout->setBrush(QColor(255, 255, 255, 210));
    m_readout->setPadding(QMargins(4, 2, 4, 2));
    m_readout->setText(QString());
    m_readout->setVisible(false);
    xAxis->setLabel(tr("Range (m)"));
    legend->setVisible(true);
    legend->setFont(QFont(font().family(), 8));
    axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignRight | Qt::AlignBottom);
    legend->setBrush(QColor(255, 255, 255, 200));
    setContextMenuPolicy(Qt::CustomContextMenu);
    connect(this, &QWidget::customContextMenuRequested, this, &ProfilePlot::showMenu);
    connect(this, &QCustomPlot::mouseMove, this, [this](QMouseEvent *e) { updateCursor(xAxis->pixelToCoord(e->pos().x())); });
    setDisplay(m_display);
}

void ProfilePlot::setDisplay(const ProfileDisplay &display)
{
    const bool scaleChanged = display.scale != m_display.scale;
    const bool levelsChanged = display.referenceDb != m_display.referenceDb || display.dynamicRangeDb != m_display.dynamicRangeDb;
    m_display = display;
    yAxis->setLabel(display.scale == LevelScale::Db ? tr("Level (dBFS)") : tr("Amplitude (full scale = 1)"));
    if (scaleChanged || levelsChanged)
        resetView();
    m_shownRevision = 0; // redraw the traces in the new form
    refresh();
}

void ProfilePlot::resetView()
{
    const DerivedParams &d = m_data->derived();
    const double top = d.rangeMaxM > 0 ? std::min(d.rangeMaxM * 1.15, m_data->binM() * (m_data->spectrumDb().size())) : 10.0;
    xAxis->setRange(0, top > 0 ? top : 10.0);
    if (m_display.scale == LevelScale::Db)
        yAxis->setRange(m_display.referenceDb - m_display.dynamicRangeDb, m_display.referenceDb);
    else
        yAxis->setRange(0, dbToLinear(m_display.referenceDb));
}

void ProfilePlot::rebuildConfiguration()
{
    const DerivedParams &d = m_data->derived();
    m_belowBand->topLeft->setCoords(-1e6, 0);
    m_belowBand->bottomRight->setCoords(d.rangeMinM, 1);
    m_aboveBand->topLeft->setCoords(d.rangeMaxM, 0);
    m_aboveBand->bottomRight->setCoords(1e6, 1);
    resetView();
}

void ProfilePlot::setTrace(QCPGraph *graph, const std::vector<float> &db, bool visible)
{
    graph->setVisible(visible);
    if (!visible)
        return;
    const double binM = m_data->binM();
    m_points.resize(static_cast<int>(db.size()));
    for (int i = 0; i < m_points.size(); ++i)
        m_points[i] = QCPGraphData(i * binM, toScale(db[static_cast<std::size_t>(i)], m_display.scale));
    graph->data()->set(m_points, true);
}

void ProfilePlot::refresh()
{
    if (m_data->configRevision() != m_shownConfig) {
        m_shownConfig = m_data->configRevision();
        rebuildConfiguration();
    }
    if (m_data->revision() == m_shownRevision || !m_data->hasData())
        return;
    m_shownRevision = m_data->revision();
    TraceStatistics &t = m_data->traces();
    setTrace(m_live, t.live(), true);
    setTrace(m_average, t.average(), m_display.average);
    setTrace(m_peak, t.peak(), m_display.peakHold);
    setTrace(m_min, t.minimum(), m_display.minHold);
    updateDetections();
    updateMarkers();
    if (m_cursorRangeM >= 0)
        updateCursor(m_cursorRangeM);
    replot(rpQueuedReplot);
}

void ProfilePlot::updateDetections()
{
    const auto &targets = m_data->targets();
    QVector<QCPGraphData> points;
    m_shownDetections = 0;
    for (std::size_t i = 0; i < targets.size(); ++i) {
        const double y = toScale(targets[i].levelDb, m_display.scale);
        // On the spectrum's (raw) axis, labelled with the range, calibrated when one is applied.
        const double x = targets[i].bin * m_data->binM();
        points.push_back(QCPGraphData(x, y));
        if (i < m_labels.size()) {
            m_labels[i]->position->setCoords(x, y);
            m_labels[i]->setText(tr("%1 m").arg(targets[i].rangeM, 0, 'f', 3));
            m_labels[i]->setVisible(true);
        }
        ++m_shownDetections;
    }
    std::sort(points.begin(), points.end(), [](const QCPGraphData &a, const QCPGraphData &b) { return a.key < b.key; });
    for (std::size_t i = targets.size(); i < m_labels.size(); ++i)
        m_labels[i]->setVisible(false);
    m_detections->data()->set(points, true);
}

void ProfilePlot::setMarker(int which, double rangeM)
{
    Marker &m = m_markers[which & 1];
    m.set = true;
    m.rangeM = std::max(0.0, rangeM);
    updateMarkers();
    replot(rpQueuedReplot);
}

void ProfilePlot::clearMarkers()
{
    m_markers[0] = m_markers[1] = Marker{};
    updateMarkers();
    replot(rpQueuedReplot);
}

void ProfilePlot::updateMarkers()
{
    QStringList lines;
    if (!m_cursorText.isEmpty())
        lines << m_cursorText;
    const QString names[2] = {QStringLiteral("A"), QStringLiteral("B")};
    for (int i = 0; i < 2; ++i) {
        Marker &m = m_markers[i];
        m_markerLines[i]->setVisible(m.set);
        if (!m.set)
            continue;
        const double level = levelAtRange(m_data->traces().live(), m_data->binM(), m.rangeM);
        m.levelDb = level == level ? level : m.levelDb;
        m_markerLines[i]->point1->setCoords(m.rangeM, 0);
        m_markerLines[i]->point2->setCoords(m.rangeM, 1);
        lines << markerText(names[i], m);
    }
    const QString diff = markerDifferenceText(m_markers[0], m_markers[1]);
    if (!diff.isEmpty())
        lines << diff;
    m_readout->setText(lines.join(QLatin1Char('\n')));
    m_readout->setVisible(!lines.isEmpty());
    emit readoutChanged(lines.join(QStringLiteral("   ")));
}

void ProfilePlot::updateCursor(double rangeM)
{
    m_cursorRangeM = rangeM;
    const double level = levelAtRange(m_data->traces().live(), m_data->binM(), rangeM);
    if (level == level)
        m_cursorText = tr("Cursor %1 m %2 dB").arg(rangeM, 0, 'f', 3).arg(level, 0, 'f', 1);
    else
        m_cursorText.clear();
    updateMarkers();
    replot(rpQueuedReplot);
}

void ProfilePlot::keyPressEvent(QKeyEvent *event)
{
    if ((event->key() == Qt::Key_A || event->key() == Qt::Key_B) && m_cursorRangeM >= 0) {
        setMarker(event->key() == Qt::Key_A ? 0 : 1, m_cursorRangeM);
        return;
    }
    if (event->key() == Qt::Key_Escape) {
        clearMarkers();
        return;
    }
    PlotBase::keyPressEvent(event);
}

void ProfilePlot::showMenu(const QPoint &pos)
{
    const double range = xAxis->pixelToCoord(pos.x());
    QMenu menu(this);
    menu.addAction(tr("Set marker A here"), this, [this, range] { setMarker(0, range); });
    menu.addAction(tr("Set marker B here"), this, [this, range] { setMarker(1, range); });
    menu.addAction(tr("Clear markers"), this, &ProfilePlot::clearMarkers);
    menu.addSeparator();
    menu.addAction(tr("Reset view"), this, [this] { resetView(); replot(rpQueuedReplot); });
    menu.exec(mapToGlobal(pos));
}

} // namespace radar::widgets
