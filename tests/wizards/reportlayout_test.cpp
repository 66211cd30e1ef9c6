// What the PDF report and the results plots must not do, seen when looking at the four reports:
// a configuration block split across two pages, a table that runs off the page, a histogram's
// outer bars cut in half by its own axis.
#include "pdfpageflow.h"
#include "plotbuilders.h"

#include "reports.h"

#include <QPainter>
#include <QPdfWriter>
#include <QTemporaryDir>

#include <qcustomplot.h>

#include <gtest/gtest.h>

using namespace radar;
using namespace radar::wizards;

namespace {
struct PdfFixture {
    QTemporaryDir dir;
    QPdfWriter writer{dir.filePath("flow.pdf")};
    QPainter painter;
    PdfFixture()
    {
        writer.setPageSize(QPageSize(QPageSize::A4));
        writer.setResolution(150);
        painter.begin(&writer);
    }
    ~PdfFixture() { painter.end(); }
};

QStringList lines(int n)
{
    QStringList l;
    for (int i = 0; i < n; ++i)
        l << QStringLiteral("    \"key_%1\": %1,").arg(i);
    return l;
}
} // namespace

TEST(ReportLayout, ACodeBlockThatFitsOnAPageIsNotSplit)
{
    PdfFixture pdf;
    PdfPageFlow flow(pdf.writer, pdf.painter, QStringLiteral("footer"));
    while (flow.y() < pdf.writer.height() * 3 / 4) // most of the first page
        flow.text(QStringLiteral("a line of text"), 10);
    ASSERT_EQ(flow.page(), 1);
    flow.code(QStringLiteral("Configuration"), lines(25), 7);
    EXPECT_EQ(flow.page(), 2); // moved whole, heading and all
    const int heightOnItsOwnPage = flow.y();
    PdfFixture fresh;
    PdfPageFlow alone(fresh.writer, fresh.painter, QStringLiteral("footer"));
    alone.code(QStringLiteral("Configuration"), lines(25), 7);
    EXPECT_EQ(alone.page(), 1);
    EXPECT_EQ(alone.y(), heightOnItsOwnPage);
}

TEST(ReportLayout, ALongTableContinuesOnTheNextPages)
{
    PdfFixture pdf;
    PdfPageFlow flow(pdf.writer, pdf.painter, QStringLiteral("footer"));
    std::vector<std::pair<QString, QString>> rows;
    for (int i = 0; i < 150; ++i)
        rows.emplace_back(QStringLiteral("material %1").arg(i), QStringLiteral("transmittance -%1 dB").arg(i));
    flow.table(QStringLiteral("Figure"), QStringLiteral("Value"), rows, 10);
    EXPECT_GE(flow.page(), 3);
    EXPECT_LT(flow.y(), pdf.writer.height()); // never below the page's end
}

TEST(ReportLayout, AThreeColumnTableIsAsTallAsItsTallestCell)
{
    PdfFixture pdf;
    PdfPageFlow flow(pdf.writer, pdf.painter, QStringLiteral("footer"));
    flow.grid({QStringLiteral("Material"), QStringLiteral("Transmittance"), QStringLiteral("Reflectivity")},
              {{QStringLiteral("brick"), QStringLiteral("-8.0 dB"), QStringLiteral("-6.0 dB")}}, 10);
    const int oneLine = flow.y();
    PdfFixture other;
    PdfPageFlow wrapped(other.writer, other.painter, QStringLiteral("footer"));
    // A long text in the narrow last column wraps and makes its row taller.
    wrapped.grid({QStringLiteral("Material"), QStringLiteral("Transmittance"), QStringLiteral("Reflectivity")},
                 {{QStringLiteral("brick"), QStringLiteral("-8.0 dB"), QString(QStringLiteral("word ")).repeated(40)}}, 10);
    EXPECT_GT(wrapped.y(), oneLine);
    EXPECT_EQ(wrapped.page(), 1);
}

TEST(ReportLayout, TheErrorHistogramShowsItsOuterBarsWhole)
{
    characterization::RangeReport r;
    r.histogram = {-0.10, 0.025, {6, 9, 3, 9, 3, 9, 6, 0, 12}};
    r.refinedHistogram = {-0.04, 0.02, {3, 23, 31}};
    QCustomPlot plot;
    plots::rangeHistogram(&plot, r);
    EXPECT_LE(plot.xAxis->range().lower, -10.0 + 1e-9);            // the first bin's left edge, cm
    EXPECT_GE(plot.xAxis->range().upper, (-0.10 + 9 * 0.025) * 100 - 1e-9); // the last bin's right edge
    EXPECT_GT(plot.yAxis->range().upper, 31.0);                    // room above the tallest bar
}
