#pragma once
// The figures of a report as rows of label and value, for the results page's table and the
// PDF: widths, peaks and sidelobes, error statistics and the fit, materials' values,
// visibility angle and diffuse floor.

#include "reports.h"

#include <QString>
#include <QStringList>

#include <utility>
#include <variant>
#include <vector>

namespace radar::wizards {

using AnyReport = std::variant<characterization::BeamReport, characterization::RangeReport, characterization::MaterialsReport,
                               characterization::VisibilityReport>;
using SummaryRows = std::vector<std::pair<QString, QString>>;

SummaryRows summaryRows(const AnyReport &report);

// The materials' values laid out as thesis Table 6.1: one row per sample, its transmittance
// and its reflectivity in dB. No rows for the other procedures.
struct SampleTable {
    QStringList header;
    std::vector<QStringList> rows;
};
SampleTable sampleTable(const AnyReport &report);

} // namespace radar::wizards
