#include "reportpdf.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QFile>
#include <QLocale>
#include <QPainter>
#include <QPdfWriter>

namespace radar::wizards {

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("radar::wizards", text);
}

// Lays text and pictures down the pages, starting a new page when the next one does not fit.
class PageFlow {
public:
    PageFlow(QPdfWriter &writer, QPainter &painter) : m_writer(writer), m_p(painter)
    {
        m_width = m_writer.width();
        m_height = m_writer.height();
    }
    void text(const QString &t, int pointSize, bool bold = false)
    {
        QFont f = m_p.font();
        f.setPointSize(pointSize);
        f.setBold(bold);
        m_p.setFont(f);
        const QRect bounds = m_p.boundingRect(QRect(0, 0, m_width, m_height), Qt::TextWordWrap, t);
        room(bounds.height());
        m_p.drawText(QRect(0, m_y, m_width, bounds.height()), Qt::TextWordWrap, t);
        m_y += bounds.height() + bounds.height() / 4;
    }
    void picture(const QPixmap &pm)
    {
        const int w = m_width * 8 / 10;
        const int h = pm.width() > 0 ? w * pm.height() / pm.width() : 0;
        room(h);
        m_p.drawPixmap(QRect((m_width - w) / 2, m_y, w, h), pm);
        m_y += h + m_height / 60;
    }

private:
    void room(int h)
    {
        if (m_y > 0 && m_y + h > m_height) {
            m_writer.newPage();
            m_y = 0;
        }
    }
    QPdfWriter &m_writer;
    QPainter &m_p;
    int m_width = 0, m_height = 0, m_y = 0;
};

QPixmap render(QWidget *w)
{
    if (w->width() < 200 || w->height() < 150)
        w->resize(800, 500);
    return w->grab();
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
        PageFlow flow(writer, painter);
        flow.text(report.title, 18, true);
        flow.text(tr("Date: %1").arg(QLocale().toString(QDateTime::currentDateTime(), QLocale::LongFormat)), 10);
        flow.text(tr("Server: %1").arg(report.server), 10);
        flow.text(tr("Recording: %1").arg(report.recordingPath), 10);
        flow.text(tr("Results"), 13, true);
        for (const auto &[label, value] : report.rows)
            flow.text(label + QStringLiteral(": ") + value, 10);
        for (const auto &[caption, widget] : report.figures) {
            flow.text(caption, 12, true);
            flow.picture(render(widget));
        }
        flow.text(tr("Configuration (CONFigure:ALL?)"), 12, true);
        flow.text(report.configJson, 7);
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
