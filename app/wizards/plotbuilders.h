#pragma once
// The wizards' QCustomPlot figures, filled from the procedures' reports: the beam map, the
// range response image, estimates and error histogram, the materials' mean spectra, the
// visibility curve and the current spectrum. The run page's previews and the results page
// (and so the PDF) draw the same figures.

#include "reports.h"

#include "frame.h"
#include "procedureparams.h"

#include <QString>

class QCustomPlot;
class QWidget;

namespace radar::wizards::plots {

QCustomPlot *newPlot(QWidget *parent = nullptr);
// Pan x tilt, dB relative to the strongest node; nodes not measured yet stay blank.
void beamMap(QCustomPlot *plot, const characterization::BeamReport &report, const characterization::BeamParams &params);
// Level against angle of both cross-sections through the maximum.
void crossSections(QCustomPlot *plot, const characterization::BeamReport &report);
// Each step's mean spectrum as a row: range bins against true range (thesis Fig. 6.4/6.5).
void rangeImage(QCustomPlot *plot, const characterization::RangeReport &report);
// Estimated against true range for both estimators (Fig. 6.7).
void rangeEstimates(QCustomPlot *plot, const characterization::RangeReport &report);
// Error histograms of both estimators (Fig. 6.6).
void rangeHistogram(QCustomPlot *plot, const characterization::RangeReport &report);
// The mean spectra overlaid, sample and reflector ranges marked (Fig. 6.8).
void materialsSpectra(QCustomPlot *plot, const characterization::MaterialsReport &report);
// Level against angle (Fig. 6.10).
void visibilityLevels(QCustomPlot *plot, const characterization::VisibilityReport &report);
void spectrum(QCustomPlot *plot, const Frame &frame, double binM);

} // namespace radar::wizards::plots
