#pragma once
// The PDF report of a run: title, date, server identity, the run's outcome, the summary table,
// every figure of the results page (rendered from the same widgets) and the configuration.
// QPdfWriter, A4, numbered pages.

#include "reportsummary.h"

#include <QString>
#include <QWidget>

#include <utility>
#include <vector>

namespace radar::wizards {

struct PdfReport {
    QString title;
    QString server;
    QString configJson;
    QString recordingPath;
    QString outcome;                                      // all steps measured, or why it stopped
    SummaryRows rows;
    SampleTable samples;                                  // materials: thesis Table 6.1
    std::vector<std::pair<QString, QWidget *>> figures;  // caption, widget
};

// False with `error` (one sentence) when the file cannot be written.
bool writePdfReport(const QString &path, const PdfReport &report, QString &error);

} // namespace radar::wizards
