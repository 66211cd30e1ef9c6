#pragma once
// The results page: the procedure's figures (QCustomPlot maps, images and histograms; Qt Charts
// polar cross-sections and the materials' bars), the summary table, and the exports: the PDF
// report, the JSON report (cli.md's keys) and the CSV of the raw per-step values; after a range
// run its fit as the range calibration the workbench and radar-map apply (rangecalibration.h).

#include "reportpdf.h"

#include <QWizardPage>

class QGridLayout;
class QLabel;
class QPushButton;
class QTableWidget;

namespace radar::wizards {

class WizardContext;

class ResultsPage : public QWizardPage {
    Q_OBJECT
public:
    ResultsPage(WizardContext *context, QWidget *parent = nullptr);
    void initializePage() override;

    // Each false with `error` (one sentence) when the file cannot be written.
    bool exportPdf(const QString &path, QString &error);
    bool exportJson(const QString &path, QString &error);
    bool exportCsv(const QString &path, QString &error);
    bool exportCalibration(const QString &path, QString &error);
    QPushButton *calibrationButton() const { return m_saveCalibration; }
    const std::vector<std::pair<QString, QWidget *>> &figures() const { return m_figures; }
    QTableWidget *table() const { return m_table; }
    // Materials only (thesis Table 6.1), else nullptr.
    QTableWidget *sampleTable() const { return m_samples; }

private:
    void build();
    void addFigure(const QString &caption, QWidget *figure);
    void exportWithDialog(const QString &filter, const QString &suffix, bool (ResultsPage::*write)(const QString &, QString &));

    WizardContext *m_context;
    QWidget *m_grid;
    QTableWidget *m_table;
    QTableWidget *m_samples = nullptr;
    QWidget *m_tableCell;
    QLabel *m_recording;
    QLabel *m_outcome;
    QPushButton *m_saveCalibration;
    std::vector<std::pair<QString, QWidget *>> m_figures;
};

} // namespace radar::wizards
