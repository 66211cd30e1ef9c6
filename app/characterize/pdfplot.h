#pragma once
// The PDF report's figures, drawn with QPainter from the report's numbers: an x-y plot with
// axes, ticks and several series (lines or dots), a bar chart, and a colour map of a pan x tilt
// mesh. Only radar-characterize's PDF export uses it (Qt Gui; the rest of the program has no Qt).

#include <QColor>
#include <QPainter>
#include <QRectF>
#include <QString>

#include <vector>

namespace radar::characterize {

struct PlotSeries {
    std::vector<double> x, y;
    QColor colour;
    bool dots = false;
    QString name;
};

struct PlotSpec {
    QString title, xLabel, yLabel;
    std::vector<PlotSeries> series;
};

void drawPlot(QPainter &p, const QRectF &area, const PlotSpec &spec);

struct Bar {
    QString label;
    std::vector<double> values; // one per group, drawn side by side
};

void drawBars(QPainter &p, const QRectF &area, const QString &title, const std::vector<QString> &groups,
              const std::vector<QColor> &colours, const std::vector<Bar> &bars);

// Nodes at (x, y) with a level in dB (0 = strongest), coloured from -30 dB (dark) to 0 (bright).
void drawMesh(QPainter &p, const QRectF &area, const QString &title, const std::vector<double> &x,
              const std::vector<double> &y, const std::vector<double> &levelDb);

} // namespace radar::characterize
