#include "reportpdf.h"

#include "pdfpageflow.h"

#include <qcustomplot.h>

#include <QChartView>
#include <QCoreApplication>
#include <QDateTime>
#include <QFile>
#include <QJsonDocument>
#include <QLocale>
#include <QPainter>
#include <QPdfWriter>

namespace radar::wizards {

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("radar::wizards", text);
}

// A figure at a size of its own rather than the results page's cell (a tall narrow column in a
// three-column grid): line plots and bar charts wide, polar charts square. Rendered, not
// grabbed from the screen, so it is as sharp as the page allows.
QPixmap render(QWidget *w)
{
    constexpr int kWidth = 800, kWide = 450; // drawn the text's width: the plots' 9 pt labels read as about 7 pt
    if (auto *plot = qobject_cast<QCustomPlot *>(w))
        return plot->toPixmap(kWidth, kWide, 1.0);
    auto *view = qobject_cast<QChartView *>(w);
    const bool polar = view && view->chart() && view->chart()->chartType() == QChart::ChartTypePolar;
    const QSize saved = w->size();
    w->resize(polar ? QSize(kWidth * 3 / 4, kWidth * 3 / 4) : QSize(kWidth, kWide));
    const QPixmap pm = w->grab();
    w->resize(saved);
    return pm;
}

// The configuration one key a line (the server sends it compact, one line without spaces).
QStringList configLines(const QString &json)
{
    const QJsonDocument doc = QJsonDocument::fromJson(json.toUtf8());
    const QString text = doc.isNull() ? json : QString::fromUtf8(doc.toJson(QJsonDocument::Indented));
    return text.trimmed().split(QLatin1Char('\n'));
}
} // namespace

bool writePdfReport(const QString &path, const PdfReport &report, QString &error)
{
    const QString partial = path + QStringLiteral(".part");
    {
        QPdfWriter writer(partial);
        writer.setPageSize(QPageSize(QPageSize::A4));
        writer.setPageMargins(QMarginsF(15, 15, 15, 15), QPageLayout::Millimeter);
        writer.setResolution(150);
        writer.setTitle(report.title);
        writer.setCreator(QStringLiteral("radar-workbench"));
        QPainter painter;
        if (!painter.begin(&writer)) {
            error = tr("cannot write the PDF %1").arg(path);
            return false;
        }
        const QString date = QLocale().toString(QDateTime::currentDateTime(), QLocale::LongFormat);
        PdfPageFlow flow(writer, painter, report.title + QStringLiteral(" - ") + date);
        flow.heading(report.title, 18);
        flow.text(tr("Date: %1").arg(date), 10);
        flow.text(tr("Server: %1").arg(report.server), 10);
        flow.text(tr("Recording: %1").arg(report.recordingPath), 10);
        if (!report.outcome.isEmpty())
            flow.text(report.outcome, 10);
        flow.heading(tr("Results"), 13);
        flow.table(tr("Figure"), tr("Value"), report.rows, 10);
        if (!report.samples.rows.empty())
            flow.grid(report.samples.header, report.samples.rows, 10);
        for (const auto &[caption, widget] : report.figures)
            flow.figure(caption, render(widget));
        flow.code(tr("Configuration (CONFigure:ALL?)"), configLines(report.configJson), 7);
        flow.finish();
        painter.end();
    }
    QFile::remove(path);
    if (!QFile::rename(partial, path)) {
        QFile::remove(partial);
        error = tr("cannot write the PDF %1").arg(path);
        return false;
    }
    return true;
}

} // namespace radar::wizards
