#pragma once
// The wizards' Qt Charts figures: the beam's cross-sections as polar plots (thesis Fig. 6.3)
// and the materials' transmittance and reflectivity as a bar chart (Table 6.1).

#include "reports.h"

#include <QString>

#include <QChartView>

namespace radar::wizards::charts {

// Level (dB re max, clipped at -40 dB) against angle, 0 deg up.
QChartView *polarCrossSection(const characterization::CrossSection &section, const QString &title, QWidget *parent = nullptr);
QChartView *materialsBars(const characterization::MaterialsReport &report, QWidget *parent = nullptr);

} // namespace radar::wizards::charts
