#include "resultspage.h"

#include "chartbuilders.h"
#include "plotbuilders.h"
#include "wizardcontext.h"

#include "rangecalibration.h"

#include <qcustomplot.h>

#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSaveFile>
#include <QTableWidget>
#include <QVBoxLayout>

namespace radar::wizards {

using namespace characterization;

namespace {
QTableWidget *newTable(const QStringList &header)
{
    auto *t = new QTableWidget(0, static_cast<int>(header.size()));
    t->setHorizontalHeaderLabels(header);
    t->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    t->horizontalHeader()->setStretchLastSection(true);
    t->verticalHeader()->hide();
    t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    return t;
}
} // namespace

ResultsPage::ResultsPage(WizardContext *context, QWidget *parent) : QWizardPage(parent), m_context(context)
{
    setTitle(tr("Results"));
    auto *layout = new QVBoxLayout(this);
    m_outcome = new QLabel;
    m_outcome->setWordWrap(true);
    layout->addWidget(m_outcome);
    m_grid = new QWidget;
    new QGridLayout(m_grid);
    layout->addWidget(m_grid, 1);
    m_table = newTable({tr("Figure"), tr("Value")});
    // The summary and, for materials, Table 6.1 under it share one cell of the grid.
    m_tableCell = new QWidget;
    auto *tables = new QVBoxLayout(m_tableCell);
    tables->setContentsMargins(0, 0, 0, 0);
    tables->addWidget(m_table);
    auto *buttons = new QHBoxLayout;
    m_recording = new QLabel;
    m_recording->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto *pdf = new QPushButton(tr("Save PDF report..."));
    auto *json = new QPushButton(tr("Save JSON..."));
    auto *csv = new QPushButton(tr("Save CSV..."));
    m_saveCalibration = new QPushButton(tr("Save calibration..."));
    m_saveCalibration->setToolTip(tr("The fit measured = scale * true + offset as a range calibration file, "
                                     "for Characterize > Load range calibration... and radar-map --range-calibration"));
    m_saveCalibration->hide();
    buttons->addWidget(m_recording, 1);
    buttons->addWidget(pdf);
    buttons->addWidget(json);
    buttons->addWidget(csv);
    buttons->addWidget(m_saveCalibration);
    layout->addLayout(buttons);
    connect(pdf, &QPushButton::clicked, this, [this] { exportWithDialog(tr("PDF (*.pdf)"), QStringLiteral(".pdf"), &ResultsPage::exportPdf); });
    connect(json, &QPushButton::clicked, this, [this] { exportWithDialog(tr("JSON (*.json)"), QStringLiteral(".json"), &ResultsPage::exportJson); });
    connect(csv, &QPushButton::clicked, this, [this] { exportWithDialog(tr("CSV (*.csv)"), QStringLiteral(".csv"), &ResultsPage::exportCsv); });
    connect(m_saveCalibration, &QPushButton::clicked, this, [this] {
        exportWithDialog(tr("Range calibration (*.json)"), QStringLiteral(".json"), &ResultsPage::exportCalibration);
    });
}

void ResultsPage::initializePage()
{
    build();
}

void ResultsPage::addFigure(const QString &caption, QWidget *figure)
{
    figure->setToolTip(caption);
    m_figures.emplace_back(caption, figure);
}

void ResultsPage::build()
{
    for (auto &[caption, w] : m_figures)
        delete w;
    m_figures.clear();
    const AnyReport report = m_context->report();
    if (auto *b = std::get_if<BeamReport>(&report)) {
        const auto p = std::get<BeamParams>(m_context->parameters.params());
        if (p.pan.values().size() > 1 && p.tilt.values().size() > 1) {
            QCustomPlot *map = plots::newPlot();
            plots::beamMap(map, *b, p);
            addFigure(tr("Beam map (pan x tilt)"), map);
        }
        QCustomPlot *cs = plots::newPlot();
        plots::crossSections(cs, *b);
        addFigure(tr("Cross-sections through the maximum"), cs);
        if (b->horizontal && b->horizontal->anglesDeg.size() > 1)
            addFigure(tr("Horizontal cross-section (polar)"), charts::polarCrossSection(*b->horizontal, tr("Horizontal")));
        if (b->vertical && b->vertical->anglesDeg.size() > 1)
            addFigure(tr("Vertical cross-section (polar)"), charts::polarCrossSection(*b->vertical, tr("Vertical")));
    } else if (auto *r = std::get_if<RangeReport>(&report)) {
        QCustomPlot *image = plots::newPlot(), *est = plots::newPlot(), *hist = plots::newPlot();
        plots::rangeImage(image, *r);
        plots::rangeEstimates(est, *r);
        plots::rangeHistogram(hist, *r);
        addFigure(tr("Response image"), image);
        addFigure(tr("Estimated against true range"), est);
        addFigure(tr("Error histogram"), hist);
        m_saveCalibration->setEnabled(r->fit.ok);
    } else if (auto *m = std::get_if<MaterialsReport>(&report)) {
        addFigure(tr("Transmittance and reflectivity"), charts::materialsBars(*m));
        QCustomPlot *spectra = plots::newPlot();
        plots::materialsSpectra(spectra, *m);
        addFigure(tr("Mean spectra"), spectra);
    } else if (auto *v = std::get_if<VisibilityReport>(&report)) {
        QCustomPlot *levels = plots::newPlot();
        plots::visibilityLevels(levels, *v);
        addFigure(tr("Level against angle"), levels);
    }
    m_saveCalibration->setVisible(std::holds_alternative<RangeReport>(report));
    auto *grid = static_cast<QGridLayout *>(m_grid->layout());
    const int cells = static_cast<int>(m_figures.size()) + 1;
    const int columns = cells <= 2 ? 2 : (cells == 4 ? 2 : 3);
    int i = 0;
    for (auto &[caption, w] : m_figures) {
        grid->addWidget(w, i / columns, i % columns);
        ++i;
    }
    delete m_samples;
    m_samples = nullptr;
    const SampleTable samples = wizards::sampleTable(report);
    if (!samples.rows.empty()) {
        m_samples = newTable(samples.header);
        m_samples->setRowCount(static_cast<int>(samples.rows.size()));
        for (int k = 0; k < m_samples->rowCount(); ++k)
            for (int c = 0; c < samples.header.size(); ++c)
                m_samples->setItem(k, c, new QTableWidgetItem(samples.rows[static_cast<std::size_t>(k)].value(c)));
        m_tableCell->layout()->addWidget(m_samples);
    }
    grid->addWidget(m_tableCell, i / columns, i % columns);
    const SummaryRows rows = summaryRows(report);
    m_table->setRowCount(static_cast<int>(rows.size()));
    for (int k = 0; k < static_cast<int>(rows.size()); ++k) {
        m_table->setItem(k, 0, new QTableWidgetItem(rows[static_cast<std::size_t>(k)].first));
        m_table->setItem(k, 1, new QTableWidgetItem(rows[static_cast<std::size_t>(k)].second));
    }
    const Procedure *proc = m_context->runner ? m_context->runner->procedure() : nullptr;
    QString outcome = procedureTitle(m_context->kind);
    if (proc && proc->state() == ProcedureState::Failed)
        outcome = tr("The run stopped: %1. The steps measured before are shown.").arg(QString::fromStdString(proc->failureReason()));
    else if (proc && proc->state() == ProcedureState::Aborted)
        outcome = tr("The run was aborted; the %1 steps measured before are shown.").arg(proc->stepsDone());
    else if (proc)
        outcome = tr("%1: all %2 steps measured.").arg(procedureTitle(m_context->kind)).arg(proc->stepsDone());
    m_outcome->setText(outcome);
    m_recording->setText(tr("Recording: %1").arg(m_context->recording->path()));
}

bool ResultsPage::exportPdf(const QString &path, QString &error)
{
    PdfReport r;
    r.title = tr("%1 - characterization report").arg(procedureTitle(m_context->kind));
    r.server = m_context->serverIdentity();
    r.configJson = QString::fromStdString(m_context->instrument->configJson(0));
    if (m_context->runner)
        r.configJson = QString::fromStdString(m_context->runner->procedure()->info().configJson);
    r.recordingPath = m_context->recording->path();
    r.outcome = m_outcome->text();
    r.rows = summaryRows(m_context->report());
    r.samples = wizards::sampleTable(m_context->report());
    r.figures = m_figures;
    return writePdfReport(path, r, error);
}

namespace {
bool saveText(const QString &path, const QByteArray &text, QString &error)
{
    QSaveFile f(path);
    if (f.open(QIODevice::WriteOnly) && f.write(text) == text.size() && f.commit())
        return true;
    error = QCoreApplication::translate("radar::wizards::ResultsPage", "cannot write %1: %2").arg(path, f.errorString());
    return false;
}
} // namespace

bool ResultsPage::exportJson(const QString &path, QString &error)
{
    if (!m_context->runner) {
        error = tr("nothing was measured");
        return false;
    }
    const auto json = m_context->runner->procedure()->reportJson(m_context->recording->path().toStdString());
    return saveText(path, QByteArray::fromStdString(json.dump(2) + "\n"), error);
}

bool ResultsPage::exportCsv(const QString &path, QString &error)
{
    if (!m_context->runner) {
        error = tr("nothing was measured");
        return false;
    }
    return saveText(path, QByteArray::fromStdString(m_context->runner->procedure()->csv()), error);
}

bool ResultsPage::exportCalibration(const QString &path, QString &error)
{
    if (!m_context->runner) {
        error = tr("nothing was measured");
        return false;
    }
    const auto json = m_context->runner->procedure()->reportJson(m_context->recording->path().toStdString());
    RangeCalibration calibration;
    std::string why;
    if (!rangeCalibrationFromReport(json, utcTimestampNow(), calibration, why) ||
        !saveRangeCalibration(path.toStdString(), calibration, why)) {
        error = QString::fromStdString(why);
        return false;
    }
    return true;
}

void ResultsPage::exportWithDialog(const QString &filter, const QString &suffix, bool (ResultsPage::*write)(const QString &, QString &))
{
    QString path = QFileDialog::getSaveFileName(this, tr("Save"), QString(), filter);
    if (path.isEmpty())
        return;
    if (!path.endsWith(suffix, Qt::CaseInsensitive))
        path += suffix;
    QString error;
    if (!(this->*write)(path, error))
        QMessageBox::warning(this, tr("Save"), error);
}

} // namespace radar::wizards
