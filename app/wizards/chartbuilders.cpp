#include "chartbuilders.h"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QCoreApplication>
#include <QLineSeries>
#include <QPolarChart>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace radar::wizards::charts {

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("radar::wizards::charts", text);
}

constexpr double kFloorDb = -40.0;

QChartView *view(QChart *chart, QWidget *parent)
{
    chart->setMargins(QMargins(4, 4, 4, 4));
    auto *v = new QChartView(chart, parent);
    v->setRenderHint(QPainter::Antialiasing);
    v->setMinimumSize(300, 260);
    return v;
}
} // namespace

QChartView *polarCrossSection(const characterization::CrossSection &section, const QString &title, QWidget *parent)
{
    auto *chart = new QPolarChart;
    chart->setTitle(title);
    chart->legend()->hide();
    // The angular axis starts at the top: 0..360 clockwise. Negative angles go on a second
    // series at +360 so that neither draws across the circle; the two meet at the top.
    auto *left = new QLineSeries, *right = new QLineSeries;
    for (std::size_t i = 0; i < section.anglesDeg.size(); ++i) {
        const double a = section.anglesDeg[i], level = std::max(kFloorDb, section.levelsDb[i]);
        if (a < 0)
            left->append(a + 360.0, level);
        else
            right->append(a, level);
        if (a >= 0 && right->count() == 1 && left->count() > 0)
            left->append(360.0, level);
    }
    for (QLineSeries *series : {left, right}) {
        series->setPen(QPen(QColor(31, 119, 180), 2));
        chart->addSeries(series);
    }
    auto *angle = new QValueAxis;
    angle->setRange(0, 360);
    angle->setTickCount(13);
    angle->setLabelFormat(QStringLiteral("%.0f"));
    auto *radius = new QValueAxis;
    radius->setRange(kFloorDb, 0);
    radius->setTickCount(5);
    radius->setLabelFormat(QStringLiteral("%.0f dB"));
    chart->addAxis(angle, QPolarChart::PolarOrientationAngular);
    chart->addAxis(radius, QPolarChart::PolarOrientationRadial);
    for (QLineSeries *series : {left, right}) {
        series->attachAxis(angle);
        series->attachAxis(radius);
    }
    return view(chart, parent);
}

QChartView *materialsBars(const characterization::MaterialsReport &report, QWidget *parent)
{
    auto *chart = new QChart;
    chart->setTitle(tr("Transmittance and reflectivity"));
    auto *trans = new QBarSet(tr("transmittance (dB)"));
    auto *refl = new QBarSet(tr("reflectivity (dB)"));
    QStringList names;
    double lo = 0;
    for (const auto &s : report.samples) {
        names << QString::fromStdString(s.name);
        *trans << s.transmittanceDb;
        *refl << s.reflectivityDb;
        lo = std::min({lo, s.transmittanceDb, s.reflectivityDb});
    }
    auto *series = new QBarSeries;
    series->append(trans);
    series->append(refl);
    chart->addSeries(series);
    auto *x = new QBarCategoryAxis;
    x->append(names);
    x->setLabelsAngle(-90);
    auto *y = new QValueAxis;
    const double bottom = std::floor(lo / 5.0) * 5.0 - 5.0;
    y->setRange(bottom, 0);
    // Ticks on round values (the default five put them at -3.8, -7.5, -11.3 dB).
    const double step = bottom <= -10.0 ? 5.0 : 2.5;
    y->setTickCount(static_cast<int>(std::lround(-bottom / step)) + 1);
    y->setLabelFormat(QStringLiteral("%.1f"));
    y->setTitleText(tr("dB"));
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    series->attachAxis(x);
    series->attachAxis(y);
    chart->legend()->setAlignment(Qt::AlignBottom);
    return view(chart, parent);
}

} // namespace radar::wizards::charts
