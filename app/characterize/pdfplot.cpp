#include "pdfplot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace radar::characterize {

namespace {

struct Range {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    void add(double v)
    {
        if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    }
    void settle()
    {
        if (!(lo <= hi))
            lo = 0, hi = 1;
        if (hi - lo < 1e-9)
            lo -= 0.5, hi += 0.5;
    }
};

// A round tick spacing giving about five ticks over the span.
double tickStep(double span)
{
    const double raw = span / 5.0;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0}) {
        if (raw <= m * magnitude)
            return m * magnitude;
    }
    return 10.0 * magnitude;
}

QString number(double v)
{
    return QString::number(v, 'g', 4);
}

void frame(QPainter &p, const QRectF &plot, const QString &title)
{
    p.setPen(QPen(Qt::black, 0.8));
    p.setBrush(Qt::NoBrush);
    p.drawRect(plot);
    QFont f = p.font();
    f.setBold(true);
    p.save();
    p.setFont(f);
    p.drawText(QRectF(plot.left(), plot.top() - 22, plot.width(), 18), Qt::AlignLeft | Qt::AlignBottom, title);
    p.restore();
}

} // namespace

void drawPlot(QPainter &p, const QRectF &area, const PlotSpec &spec)
{
    const QRectF plot = area.adjusted(60, 28, -10, -40);
    Range rx, ry;
    for (const auto &s : spec.series) {
        for (double v : s.x)
            rx.add(v);
        for (double v : s.y)
            ry.add(v);
    }
    rx.settle();
    ry.settle();
    frame(p, plot, spec.title);
    const auto px = [&](double x) { return plot.left() + (x - rx.lo) / (rx.hi - rx.lo) * plot.width(); };
    const auto py = [&](double y) { return plot.bottom() - (y - ry.lo) / (ry.hi - ry.lo) * plot.height(); };
    p.setPen(QPen(QColor(200, 200, 200), 0.5));
    const double sx = tickStep(rx.hi - rx.lo), sy = tickStep(ry.hi - ry.lo);
    for (double t = std::ceil(rx.lo / sx) * sx; t <= rx.hi + 1e-9; t += sx) {
        p.setPen(QPen(QColor(210, 210, 210), 0.5));
        p.drawLine(QPointF(px(t), plot.top()), QPointF(px(t), plot.bottom()));
        p.setPen(Qt::black);
        p.drawText(QRectF(px(t) - 30, plot.bottom() + 2, 60, 14), Qt::AlignHCenter | Qt::AlignTop, number(t));
    }
    for (double t = std::ceil(ry.lo / sy) * sy; t <= ry.hi + 1e-9; t += sy) {
        p.setPen(QPen(QColor(210, 210, 210), 0.5));
        p.drawLine(QPointF(plot.left(), py(t)), QPointF(plot.right(), py(t)));
        p.setPen(Qt::black);
        p.drawText(QRectF(plot.left() - 58, py(t) - 7, 54, 14), Qt::AlignRight | Qt::AlignVCenter, number(t));
    }
    p.drawText(QRectF(plot.left(), plot.bottom() + 18, plot.width(), 16), Qt::AlignHCenter, spec.xLabel);
    p.save();
    p.translate(area.left() + 10, plot.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-plot.height() / 2, -8, plot.height(), 16), Qt::AlignHCenter, spec.yLabel);
    p.restore();
    p.save();
    p.setClipRect(plot);
    double legendY = plot.top() + 4;
    for (const auto &s : spec.series) {
        p.setPen(QPen(s.colour, 1.2));
        p.setBrush(s.colour);
        QPolygonF line;
        for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
            if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]))
                continue;
            if (s.dots)
                p.drawEllipse(QPointF(px(s.x[i]), py(s.y[i])), 1.5, 1.5);
            else
                line << QPointF(px(s.x[i]), py(s.y[i]));
        }
        if (!s.dots)
            p.drawPolyline(line);
        if (!s.name.isEmpty()) {
            p.drawRect(QRectF(plot.right() - 130, legendY + 3, 8, 8));
            p.setPen(Qt::black);
            p.drawText(QRectF(plot.right() - 118, legendY, 116, 14), Qt::AlignLeft | Qt::AlignVCenter, s.name);
            legendY += 15;
        }
    }
    p.restore();
}

void drawBars(QPainter &p, const QRectF &area, const QString &title, const std::vector<QString> &groups,
              const std::vector<QColor> &colours, const std::vector<Bar> &bars)
{
    const QRectF plot = area.adjusted(60, 28, -10, -40);
    Range ry;
    ry.add(0);
    for (const auto &b : bars) {
        for (double v : b.values)
            ry.add(v);
    }
    ry.settle();
    frame(p, plot, title);
    const auto py = [&](double y) { return plot.bottom() - (y - ry.lo) / (ry.hi - ry.lo) * plot.height(); };
    const double sy = tickStep(ry.hi - ry.lo);
    for (double t = std::ceil(ry.lo / sy) * sy; t <= ry.hi + 1e-9; t += sy) {
        p.setPen(QPen(QColor(210, 210, 210), 0.5));
        p.drawLine(QPointF(plot.left(), py(t)), QPointF(plot.right(), py(t)));
        p.setPen(Qt::black);
        p.drawText(QRectF(plot.left() - 58, py(t) - 7, 54, 14), Qt::AlignRight | Qt::AlignVCenter, number(t) + " dB");
    }
    const double slot = plot.width() / std::max<std::size_t>(1, bars.size());
    const double width = slot * 0.8 / std::max<std::size_t>(1, groups.size());
    for (std::size_t i = 0; i < bars.size(); ++i) {
        for (std::size_t g = 0; g < bars[i].values.size() && g < colours.size(); ++g) {
            const double x = plot.left() + slot * (i + 0.1) + width * g;
            const double v = bars[i].values[g];
            p.setPen(Qt::NoPen);
            p.setBrush(colours[g]);
            p.drawRect(QRectF(QPointF(x, py(std::max(0.0, v))), QPointF(x + width, py(std::min(0.0, v)))));
        }
        p.setPen(Qt::black);
        p.drawText(QRectF(plot.left() + slot * i, plot.bottom() + 2, slot, 14), Qt::AlignHCenter, bars[i].label);
    }
    for (std::size_t g = 0; g < groups.size() && g < colours.size(); ++g) {
        p.setPen(Qt::NoPen);
        p.setBrush(colours[g]);
        p.drawRect(QRectF(plot.left() + 6 + 150 * g, plot.bottom() + 22, 8, 8));
        p.setPen(Qt::black);
        p.drawText(QRectF(plot.left() + 18 + 150 * g, plot.bottom() + 18, 130, 16), Qt::AlignLeft, groups[g]);
    }
}

void drawMesh(QPainter &p, const QRectF &area, const QString &title, const std::vector<double> &x,
              const std::vector<double> &y, const std::vector<double> &levelDb)
{
    const QRectF plot = area.adjusted(60, 28, -10, -40);
    frame(p, plot, title);
    const std::set<double> xs(x.begin(), x.end()), ys(y.begin(), y.end());
    if (xs.empty() || ys.empty())
        return;
    const double cw = plot.width() / xs.size(), ch = plot.height() / ys.size();
    const auto column = [&](double v) { return static_cast<double>(std::distance(xs.begin(), xs.find(v))); };
    const auto row = [&](double v) { return static_cast<double>(std::distance(ys.begin(), ys.find(v))); };
    p.setPen(Qt::NoPen);
    for (std::size_t i = 0; i < std::min({x.size(), y.size(), levelDb.size()}); ++i) {
        const double t = std::clamp((levelDb[i] + 30.0) / 30.0, 0.0, 1.0);
        p.setBrush(QColor::fromHsvF(0.66 * (1.0 - t), 0.9, 0.25 + 0.75 * t));
        p.drawRect(QRectF(plot.left() + column(x[i]) * cw, plot.bottom() - (row(y[i]) + 1) * ch, cw + 0.3, ch + 0.3));
    }
    p.setPen(Qt::black);
    p.drawText(QRectF(plot.left(), plot.bottom() + 2, plot.width(), 14), Qt::AlignLeft,
               "pan " + number(*xs.begin()) + " .. " + number(*xs.rbegin()) + " deg (left to right), tilt " +
                   number(*ys.begin()) + " .. " + number(*ys.rbegin()) + " deg (bottom to top); -30 dB blue .. 0 dB red");
}

} // namespace radar::characterize
