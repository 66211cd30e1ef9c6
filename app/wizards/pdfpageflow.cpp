#include "pdfpageflow.h"

#include <QFontDatabase>
#include <QPainter>
#include <QPdfWriter>

#include <algorithm>

namespace radar::wizards {

PdfPageFlow::PdfPageFlow(QPdfWriter &writer, QPainter &painter, const QString &footer)
    : m_writer(writer), m_p(painter), m_footer(footer), m_base(painter.font())
{
    m_width = m_writer.width();
    m_footerHeight = heightOf(QStringLiteral("X"), font(8), m_width, 0) * 2;
    m_height = m_writer.height() - m_footerHeight; // the footer's band stays free
}

QFont PdfPageFlow::font(int pointSize, bool bold, bool fixed) const
{
    QFont f = fixed ? QFontDatabase::systemFont(QFontDatabase::FixedFont) : m_base;
    f.setPointSize(pointSize);
    f.setBold(bold);
    return f;
}

int PdfPageFlow::heightOf(const QString &text, const QFont &f, int width, int flags) const
{
    m_p.setFont(f);
    return m_p.boundingRect(QRect(0, 0, width, 1 << 20), flags, text).height();
}

void PdfPageFlow::room(int height)
{
    if (m_y > 0 && m_y + height > m_height)
        newPage();
}

void PdfPageFlow::newPage()
{
    footer();
    m_writer.newPage();
    ++m_page;
    m_y = 0;
}

void PdfPageFlow::footer()
{
    m_p.setFont(font(8));
    m_p.setPen(Qt::darkGray);
    const QRect band(0, m_height + m_footerHeight / 2, m_width, m_footerHeight / 2);
    m_p.drawText(band, Qt::AlignLeft | Qt::AlignVCenter, m_footer);
    m_p.drawText(band, Qt::AlignRight | Qt::AlignVCenter, QString::number(m_page));
    m_p.setPen(Qt::black);
}

void PdfPageFlow::finish()
{
    footer();
}

void PdfPageFlow::heading(const QString &t, int pointSize)
{
    const QFont f = font(pointSize, true);
    const int h = heightOf(t, f, m_width, Qt::TextWordWrap);
    room(h * 4); // never alone at the foot of a page: some of what it heads comes with it
    m_y += m_y > 0 ? h / 2 : 0;
    m_p.setFont(f);
    m_p.drawText(QRect(0, m_y, m_width, h), Qt::TextWordWrap, t);
    m_y += h + h / 4;
}

void PdfPageFlow::text(const QString &t, int pointSize)
{
    const QFont f = font(pointSize);
    const int h = heightOf(t, f, m_width, Qt::TextWordWrap);
    room(h);
    m_p.setFont(f);
    m_p.drawText(QRect(0, m_y, m_width, h), Qt::TextWordWrap, t);
    m_y += h + h / 5;
}

void PdfPageFlow::code(const QString &title, const QStringList &lines, int pointSize)
{
    const QFont f = font(pointSize, false, true);
    std::vector<int> heights;
    int total = heightOf(title, font(12, true), m_width, Qt::TextWordWrap) * 2;
    for (const QString &line : lines) {
        heights.push_back(heightOf(line.isEmpty() ? QStringLiteral(" ") : line, f, m_width, Qt::TextWrapAnywhere));
        total += heights.back();
    }
    if (total <= m_height)
        room(total);
    heading(title, 12);
    m_p.setFont(f);
    for (int i = 0; i < static_cast<int>(lines.size()); ++i) {
        room(heights[static_cast<std::size_t>(i)]);
        m_p.setFont(f);
        m_p.drawText(QRect(0, m_y, m_width, heights[static_cast<std::size_t>(i)]), Qt::TextWrapAnywhere, lines[i]);
        m_y += heights[static_cast<std::size_t>(i)];
    }
}

void PdfPageFlow::table(const QString &first, const QString &second, const std::vector<std::pair<QString, QString>> &rows, int pointSize)
{
    std::vector<QStringList> cells;
    cells.reserve(rows.size());
    for (const auto &[a, b] : rows)
        cells.push_back({a, b});
    grid({first, second}, cells, pointSize);
}

void PdfPageFlow::grid(const QStringList &header, const std::vector<QStringList> &rows, int pointSize)
{
    const int columns = std::max<int>(1, static_cast<int>(header.size()));
    const int pad = m_width / 150;
    std::vector<int> left(static_cast<std::size_t>(columns) + 1, m_width);
    left[0] = 0;
    const int labelWidth = columns > 1 ? m_width * 2 / 5 : m_width;
    for (int c = 1; c < columns; ++c)
        left[static_cast<std::size_t>(c)] = labelWidth + (m_width - labelWidth) * (c - 1) / (columns - 1);
    auto row = [&](const QStringList &cells, bool bold) {
        const QFont f = font(pointSize, bold);
        const int flags = Qt::TextWordWrap | Qt::AlignVCenter;
        auto cell = [&](int c) {
            const auto i = static_cast<std::size_t>(c);
            return QRect(left[i], m_y, left[i + 1] - left[i], 0);
        };
        int h = 0;
        for (int c = 0; c < columns; ++c)
            h = std::max(h, heightOf(cells.value(c), f, cell(c).width() - 2 * pad, flags));
        h += 2 * pad;
        room(h);
        m_p.setFont(f);
        if (bold)
            m_p.fillRect(QRect(0, m_y, m_width, h), QColor(235, 235, 235));
        for (int c = 0; c < columns; ++c) {
            const QRect r = cell(c).adjusted(0, 0, 0, h);
            m_p.setPen(QColor(170, 170, 170));
            m_p.drawRect(r);
            m_p.setPen(Qt::black);
            m_p.drawText(r.adjusted(pad, pad, -pad, -pad), flags, cells.value(c));
        }
        m_y += h;
    };
    row(header, true);
    for (const QStringList &cells : rows)
        row(cells, false);
    m_y += m_height / 60;
}

void PdfPageFlow::figure(const QString &caption, const QPixmap &pm)
{
    const QFont f = font(11, true);
    const int captionHeight = heightOf(caption, f, m_width, Qt::TextWordWrap);
    // As wide as the text, but never more than half a page tall, so two figures share a page.
    int w = m_width, h = pm.width() > 0 ? w * pm.height() / pm.width() : 0;
    if (h > m_height / 2) {
        w = w * (m_height / 2) / h;
        h = m_height / 2;
    }
    room(captionHeight * 3 / 2 + h);
    m_y += m_y > 0 ? captionHeight / 2 : 0;
    m_p.setFont(f);
    m_p.drawText(QRect(0, m_y, m_width, captionHeight), Qt::TextWordWrap, caption);
    m_y += captionHeight + captionHeight / 4;
    m_p.drawPixmap(QRect((m_width - w) / 2, m_y, w, h), pm);
    m_y += h + m_height / 60;
}

} // namespace radar::wizards
