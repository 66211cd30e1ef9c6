#pragma once
// The PDF report of a run: title, date, server identity, configuration, every figure of the
// results page (rendered from the same widgets) and the summary table. QPdfWriter, A4.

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
    SummaryRows rows;
    std::vector<std::pair<QString, QWidget *>> figures;  // caption, widget
};

// False with `error` (one sentence) when the file cannot be written.
bool writePdfReport(const QString &path, const PdfReport &report, QString &error);

} // namespace radar::wizards
