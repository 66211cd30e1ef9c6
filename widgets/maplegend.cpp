#include "maplegend.h"

#include <QFontMetricsF>

#include <algorithm>

namespace radar::widgets {

namespace {
constexpr double kMargin = 8; // from the view's top right corner
} // namespace

QFont MapLegend::font(const QFont &viewFont)
{
    QFont f = viewFont;
    if (f.pointSizeF() > 0)
        f.setPointSizeF(std::max(7.0, f.pointSizeF() * 0.85));
    else if (f.pixelSize() > 0)
        f.setPixelSize(std::max(9, static_cast<int>(f.pixelSize() * 0.85)));
    return f;
}

QString MapLegend::title(bool open)
{
    // ▴ / ▾ say which way a click turns it.
    return open ? tr("Legend \u25B4") : tr("Legend \u25BE");
}

MapLegend::Layout MapLegend::layout(const std::vector<QString> &rowTexts, const QSizeF &viewSize, const QFont &font, Mode mode)
{
    Layout l;
    if (rowTexts.empty())
        return l;
    const QFontMetricsF fm(font);
    l.pad = 5;
    l.rowHeight = fm.height() + 4;
    l.swatch = 40;
    for (const QString &t : rowTexts)
        l.textWidth = std::max(l.textWidth, fm.horizontalAdvance(t));
    const double titleW = std::max(fm.horizontalAdvance(title(true)), fm.horizontalAdvance(title(false))) + 2 * l.pad;
    const double openW = std::max(titleW, l.pad * 3 + l.swatch + l.textWidth);
    const double openH = l.pad * 2 + l.rowHeight * double(rowTexts.size() + 1);
    const bool fits = openW <= kMaxWidthPart * viewSize.width() && openH <= kMaxHeightPart * viewSize.height();
    l.open = mode == Mode::Open || (mode == Mode::Auto && fits);
    const double right = viewSize.width() - kMargin;
    if (l.open) {
        l.box = QRectF(right - openW, kMargin, openW, openH);
        l.button = QRectF(l.box.left(), l.box.top(), openW, l.rowHeight + l.pad);
        l.firstRowTop = l.button.bottom();
    } else {
        l.button = QRectF(right - titleW, kMargin, titleW, l.rowHeight + 2);
        l.box = l.button;
    }
    return l;
}

} // namespace radar::widgets
