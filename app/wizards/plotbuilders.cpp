#include "plotbuilders.h"

#include <qcustomplot.h>

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <limits>

namespace radar::wizards::plots {

using namespace characterization;

namespace {

QString tr(const char *text)
{
    return QCoreApplication::translate("radar::wizards::plots", text);
}

const QColor kColors[] = {QColor(31, 119, 180), QColor(214, 39, 40), QColor(44, 160, 44), QColor(255, 127, 14), QColor(148, 103, 189),
                          QColor(140, 86, 75), QColor(227, 119, 194), QColor(127, 127, 127), QColor(188, 189, 34), QColor(23, 190, 207)};

QColor color(int i)
{
    return kColors[static_cast<std::size_t>(i) % std::size(kColors)];
}

void clear(QCustomPlot *plot)
{
    plot->clearPlottables();
    plot->clearItems();
    plot->legend->setVisible(false);
    for (QCPColorScale *s : plot->findChildren<QCPColorScale *>())
        plot->plotLayout()->remove(s);
    plot->plotLayout()->simplify();
}

QCPColorMap *colorMap(QCustomPlot *plot, int nx, int ny, QCPRange x, QCPRange y, const QString &scaleLabel)
{
    auto *map = new QCPColorMap(plot->xAxis, plot->yAxis);
    map->data()->setSize(nx, ny);
    map->data()->setRange(x, y);
    map->data()->fill(std::numeric_limits<double>::quiet_NaN());
    QCPColorGradient g(QCPColorGradient::gpJet);
    g.setNanHandling(QCPColorGradient::nhTransparent);
    map->setGradient(g);
    map->setInterpolate(false);
    auto *scale = new QCPColorScale(plot);
    plot->plotLayout()->addElement(0, 1, scale);
    scale->setType(QCPAxis::atRight);
    scale->axis()->setLabel(scaleLabel);
    map->setColorScale(scale);
    auto *group = new QCPMarginGroup(plot);
    plot->axisRect()->setMarginGroup(QCP::msBottom | QCP::msTop, group);
    scale->setMarginGroup(QCP::msBottom | QCP::msTop, group);
    return map;
}

int indexOf(const std::vector<double> &values, double v)
{
    for (std::size_t i = 0; i < values.size(); ++i)
        if (std::abs(values[i] - v) < 1e-6)
            return static_cast<int>(i);
    return -1;
}

QCPRange span(const std::vector<double> &v, double halfStep)
{
    if (v.empty())
        return {0, 1};
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    return {*lo - halfStep, *hi + halfStep};
}

QCPGraph *line(QCustomPlot *plot, const QVector<double> &x, const QVector<double> &y, const QColor &c, const QString &name)
{
    QCPGraph *g = plot->addGraph();
    g->setData(x, y, true);
    g->setPen(QPen(c, 1.6));
    g->setName(name);
    return g;
}

// A dashed guide through two points (the -3 dB level, the ideal estimate, a marked range).
void dashedLine(QCustomPlot *plot, QPointF a, QPointF b, const QColor &c = Qt::gray)
{
    auto *guide = new QCPItemStraightLine(plot);
    guide->point1->setCoords(a);
    guide->point2->setCoords(b);
    guide->setPen(QPen(c, 1, Qt::DashLine));
}

void showLegend(QCustomPlot *plot)
{
    plot->legend->setVisible(true);
    plot->legend->setFont(QFont(plot->font().family(), 8));
    plot->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
}

} // namespace

QCustomPlot *newPlot(QWidget *parent)
{
    auto *plot = new QCustomPlot(parent);
    plot->setMinimumSize(320, 220);
    plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    return plot;
}

void beamMap(QCustomPlot *plot, const BeamReport &report, const BeamParams &params)
{
    clear(plot);
    const std::vector<double> pans = params.pan.values(), tilts = params.tilt.values();
    const double hp = pans.size() > 1 ? std::abs(params.pan.step) / 2 : 1.0, ht = tilts.size() > 1 ? std::abs(params.tilt.step) / 2 : 1.0;
    QCPColorMap *map = colorMap(plot, static_cast<int>(pans.size()), static_cast<int>(tilts.size()), {span(pans, 0).lower, span(pans, 0).upper},
                                {span(tilts, 0).lower, span(tilts, 0).upper}, tr("level (dB re max)"));
    for (const BeamNode &n : report.nodes) {
        const int i = indexOf(pans, n.panDeg), j = indexOf(tilts, n.tiltDeg);
        if (i >= 0 && j >= 0)
            map->data()->setCell(i, j, n.levelDb);
    }
    map->setDataRange({-30, 0});
    plot->xAxis->setLabel(tr("pan (deg)"));
    plot->yAxis->setLabel(tr("tilt (deg)"));
    plot->xAxis->setRange(span(pans, hp));
    plot->yAxis->setRange(span(tilts, ht));
    plot->replot();
}

void crossSections(QCustomPlot *plot, const BeamReport &report)
{
    clear(plot);
    int i = 0;
    for (const auto &[cs, name] : {std::pair{&report.horizontal, tr("horizontal (pan)")}, std::pair{&report.vertical, tr("vertical (tilt)")}}) {
        if (cs->has_value() && (*cs)->anglesDeg.size() > 1)
            line(plot, QVector<double>((*cs)->anglesDeg.begin(), (*cs)->anglesDeg.end()),
                 QVector<double>((*cs)->levelsDb.begin(), (*cs)->levelsDb.end()), color(i), name);
        ++i;
    }
    dashedLine(plot, {0, -3}, {1, -3});
    plot->xAxis->setLabel(tr("angle (deg)"));
    plot->yAxis->setLabel(tr("level (dB re max)"));
    plot->rescaleAxes();
    plot->yAxis->setRange(std::max(-40.0, plot->yAxis->range().lower), 1.0);
    showLegend(plot);
    // The main lobe fills the top; below it, between the flanks, the plot is empty.
    plot->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignHCenter);
    plot->replot();
}

void rangeImage(QCustomPlot *plot, const RangeReport &report)
{
    clear(plot);
    if (report.steps.empty()) {
        plot->replot();
        return;
    }
    std::size_t bins = 0;
    for (const auto &s : report.steps)
        bins = std::max(bins, s.meanDb.size());
    const double first = report.steps.front().trueM, last = report.steps.back().trueM;
    const int rows = static_cast<int>(report.steps.size());
    QCPColorMap *map = colorMap(plot, static_cast<int>(bins), rows, {0, (bins - 1) * report.binM}, {first, rows > 1 ? last : first + 0.01},
                                tr("level (dBFS)"));
    for (int r = 0; r < rows; ++r) {
        const auto &db = report.steps[static_cast<std::size_t>(r)].meanDb;
        for (std::size_t b = 0; b < db.size(); ++b)
            map->data()->setCell(static_cast<int>(b), r, db[b]);
    }
    map->rescaleDataRange(true);
    plot->xAxis->setLabel(tr("range bin (m)"));
    plot->yAxis->setLabel(tr("true range (m)"));
    plot->rescaleAxes();
    plot->xAxis->setRange(0, std::max(1.0, last * 1.3)); // the bins beyond the farthest step hold only noise
    plot->replot();
}

void rangeEstimates(QCustomPlot *plot, const RangeReport &report)
{
    clear(plot);
    QVector<double> t, m, r;
    for (const auto &s : report.steps) {
        for (double v : s.measuredM) {
            t << s.trueM;
            m << v;
        }
        for (double v : s.refinedM)
            r << v;
    }
    QCPGraph *gm = line(plot, t, m, color(1), tr("maximum bin (thesis)"));
    gm->setLineStyle(QCPGraph::lsNone);
    gm->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, color(1), 3));
    QCPGraph *gr = line(plot, t.mid(0, r.size()), r, color(0), tr("refined"));
    gr->setLineStyle(QCPGraph::lsNone);
    gr->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, color(0), 3));
    dashedLine(plot, {0, 0}, {1, 1});
    plot->xAxis->setLabel(tr("true range (m)"));
    plot->yAxis->setLabel(tr("estimated range (m)"));
    plot->rescaleAxes();
    // A margin, so the first and last steps' dots are not cut in half by the axes.
    for (QCPAxis *axis : {plot->xAxis, plot->yAxis})
        axis->scaleRange(1.08, axis->range().center());
    showLegend(plot);
    plot->legend->setVisible(true);
    plot->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignLeft);
    plot->replot();
}

void rangeHistogram(QCustomPlot *plot, const RangeReport &report)
{
    clear(plot);
    int i = 0;
    double fromCm = 0, toCm = 0, most = 1;
    bool any = false;
    for (const auto &[h, name] : {std::pair{&report.histogram, tr("maximum bin (thesis)")}, std::pair{&report.refinedHistogram, tr("refined")}}) {
        if (h->counts.empty() || h->binWidthM <= 0) {
            ++i;
            continue;
        }
        const double lo = h->fromM * 100.0, hi = (h->fromM + h->counts.size() * h->binWidthM) * 100.0;
        fromCm = any ? std::min(fromCm, lo) : lo;
        toCm = any ? std::max(toCm, hi) : hi;
        any = true;
        most = std::max(most, static_cast<double>(*std::max_element(h->counts.begin(), h->counts.end())));
        auto *bars = new QCPBars(plot->xAxis, plot->yAxis);
        QVector<double> x, y;
        for (std::size_t k = 0; k < h->counts.size(); ++k) {
            x << (h->fromM + (k + 0.5) * h->binWidthM) * 100.0;
            y << h->counts[k];
        }
        bars->setData(x, y, true);
        bars->setWidth(h->binWidthM * 100.0 * 0.9);
        QColor c = color(i == 0 ? 1 : 0);
        bars->setPen(QPen(c));
        c.setAlpha(110);
        bars->setBrush(c);
        bars->setName(name);
        ++i;
    }
    plot->xAxis->setLabel(tr("error (cm)"));
    plot->yAxis->setLabel(tr("frames"));
    // The bins' edges, not their centres (rescaleAxes cut the outer bars in half), and room
    // above the tallest bar for the legend.
    plot->xAxis->setRange(fromCm, toCm > fromCm ? toCm : fromCm + 1);
    plot->yAxis->setRange(0, most * 1.25);
    showLegend(plot);
    plot->replot();
}

void materialsSpectra(QCustomPlot *plot, const MaterialsReport &report)
{
    clear(plot);
    for (std::size_t i = 0; i < report.meanSpectraDb.size(); ++i) {
        const auto &db = report.meanSpectraDb[i];
        QVector<double> x, y;
        for (std::size_t b = 0; b < db.size(); ++b) {
            x << b * report.binM;
            y << db[b];
        }
        line(plot, x, y, color(static_cast<int>(i)), QString::fromStdString(i < report.spectrumNames.size() ? report.spectrumNames[i] : std::string()))
            ->setPen(QPen(color(static_cast<int>(i)), 1.1));
    }
    plot->rescaleAxes();
    for (double at : {report.sampleM, report.reflectorM})
        dashedLine(plot, {at, 0}, {at, 1}, Qt::darkGray);
    plot->xAxis->setLabel(tr("range (m)"));
    plot->yAxis->setLabel(tr("level (dBFS)"));
    plot->xAxis->setRange(0, std::max(1.0, report.reflectorM * 1.6));
    plot->yAxis->setRange(std::max(-100.0, plot->yAxis->range().lower), plot->yAxis->range().upper + 3);
    showLegend(plot);
    // Ten names in one column covered the reflector's echo; in columns of five, bottom right,
    // they sit below the spectra's noise floor.
    plot->legend->setWrap(5);
    plot->legend->setFillOrder(QCPLayoutGrid::foRowsFirst, true);
    plot->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignRight);
    plot->replot();
}

void visibilityLevels(QCustomPlot *plot, const VisibilityReport &report)
{
    clear(plot);
    QVector<double> a, l;
    for (const AngleLevel &p : report.angles) {
        a << p.angleDeg;
        l << p.levelDb;
    }
    QCPGraph *g = line(plot, a, l, color(0), tr("level"));
    g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, 4));
    dashedLine(plot, {0, -3}, {1, -3});
    plot->xAxis->setLabel(tr("incidence angle (deg)"));
    plot->yAxis->setLabel(tr("level (dB re max)"));
    plot->rescaleAxes();
    plot->yAxis->setRange(std::max(-45.0, plot->yAxis->range().lower - 1), 1.0);
    plot->replot();
}

void spectrum(QCustomPlot *plot, const Frame &frame, double binM)
{
    if (plot->graphCount() == 0) {
        clear(plot);
        plot->addGraph()->setPen(QPen(color(0), 1.2));
        plot->xAxis->setLabel(tr("range (m)"));
        plot->yAxis->setLabel(tr("level (dBFS)"));
    }
    QVector<double> x, y;
    for (std::size_t b = 0; b < frame.spectrumDb.size(); ++b) {
        x << b * binM;
        y << frame.spectrumDb[b];
    }
    plot->graph(0)->setData(x, y, true);
    plot->rescaleAxes();
    plot->replot(QCustomPlot::rpQueuedReplot);
}

} // namespace radar::wizards::plots
