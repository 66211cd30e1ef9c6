#include "waterfallwidget.h"

#include "livedata.h"

#include <QMouseEvent>
#include <QPainter>

#include <cmath>

namespace radar::widgets {
namespace {
constexpr int kLeft = 58, kBottom = 34, kTop = 6, kRight = 58;

double niceStep(double span, int wanted)
{
    const double raw = span / std::max(1, wanted);
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    for (double f : {1.0, 2.0, 5.0, 10.0})
        if (raw <= f * mag)
            return f * mag;
    return 10.0 * mag;
}
} // namespace

WaterfallWidget::WaterfallWidget(LiveData *data, QWidget *parent)
    : QWidget(parent)
    , m_data(data)
{
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(240, 140);
    // Everything is painted, including the background: no erase needed.
    setAttribute(Qt::WA_OpaquePaintEvent);
}

double WaterfallWidget::fullRangeM() const
{
    return m_data->binM() * std::max(0, m_data->waterfall().width() - 1);
}

void WaterfallWidget::resetView()
{
    m_fromM = 0;
    m_toM = 0;
    update();
}

void WaterfallWidget::setRangeView(double fromM, double toM)
{
    const double full = fullRangeM();
    if (full <= 0 || toM <= fromM)
        return;
    m_fromM = std::clamp(fromM, 0.0, full);
    m_toM = std::clamp(toM, m_fromM + 1e-3, full);
    update();
}

void WaterfallWidget::refresh()
{
    const auto pushed = m_data->waterfall().pushed();
    if (pushed == m_shownPushed)
        return;
    m_shownPushed = pushed;
    if (m_mouse.x() >= 0) {
        m_readout = readoutAt(m_mouse);
        emit readoutChanged(m_readout);
    }
    update();
}

QRect WaterfallWidget::imageArea() const
{
    return rect().adjusted(kLeft, kTop, -kRight, -kBottom);
}

void WaterfallWidget::paintEvent(QPaintEvent *)
{
    ++m_paints;
    QPainter p(this);
    p.fillRect(rect(), palette().window());
    const QRect area = imageArea();
    const WaterfallBuffer &wf = m_data->waterfall();
    p.fillRect(area, Qt::black);
    if (wf.width() > 1 && area.width() > 0 && area.height() > 0) {
        const double full = fullRangeM();
        const double to = m_toM > 0 ? m_toM : full;
        const double binM = m_data->binM();
        const double b0 = m_fromM / binM, b1 = to / binM + 1.0;
        const double rowScale = static_cast<double>(area.height()) / wf.history();
        double y = area.top();
        // The ring's two slices, newest first: no copy, no rotation of the image.
        for (const auto &slice : wf.slices()) {
            if (slice.rowCount <= 0)
                continue;
            const QRectF target(area.left(), y, area.width(), slice.rowCount * rowScale);
            const QRectF source(b0, slice.sourceRow, b1 - b0, slice.rowCount);
            p.drawImage(target, wf.image(), source);
            y += slice.rowCount * rowScale;
        }
    }
    drawRangeAxis(p, area);
    drawTimeAxis(p, area);
    drawColourBar(p, area);
    if (!m_readout.isEmpty()) {
        const QRect box = p.fontMetrics().boundingRect(m_readout).adjusted(-4, -2, 4, 2);
        QRect placed = box.translated(area.right() - box.right() - 4, area.top() + 4 - box.top());
        p.fillRect(placed, QColor(255, 255, 255, 210));
        p.setPen(Qt::black);
        p.drawText(placed, Qt::AlignCenter, m_readout);
    }
}

void WaterfallWidget::drawRangeAxis(QPainter &p, const QRect &area) const
{
    const double full = fullRangeM();
    if (full <= 0)
        return;
    const double to = m_toM > 0 ? m_toM : full;
    const double step = niceStep(to - m_fromM, std::max(2, area.width() / 90));
    p.setPen(palette().windowText().color());
    for (double r = std::ceil(m_fromM / step) * step; r <= to + 1e-9; r += step) {
        const int x = area.left() + static_cast<int>((r - m_fromM) / (to - m_fromM) * area.width());
        p.drawLine(x, area.bottom() + 1, x, area.bottom() + 5);
        p.drawText(QRect(x - 40, area.bottom() + 6, 80, 14), Qt::AlignHCenter | Qt::AlignTop, QString::number(r, 'g', 4));
    }
    p.drawText(QRect(area.left(), area.bottom() + 18, area.width(), 16), Qt::AlignHCenter, tr("Range (m)"));
}

void WaterfallWidget::drawTimeAxis(QPainter &p, const QRect &area) const
{
    const WaterfallBuffer &wf = m_data->waterfall();
    p.setPen(palette().windowText().color());
    p.save();
    p.translate(12, area.center().y());
    p.rotate(-90);
    p.drawText(QRect(-area.height() / 2, -10, area.height(), 16), Qt::AlignCenter, tr("Time ago (s)"));
    p.restore();
    if (wf.rows() < 2)
        return;
    const double newest = wf.timeOfAge(0);
    const double rowScale = static_cast<double>(area.height()) / wf.history();
    const int ticks = std::max(2, area.height() / 60);
    for (int k = 0; k <= ticks; ++k) {
        const int age = std::min(wf.rows() - 1, k * (wf.history() - 1) / ticks);
        if (k > 0 && age < k * (wf.history() - 1) / ticks)
            break; // no data that far back yet
        const int y = area.top() + static_cast<int>(age * rowScale);
        p.drawLine(area.left() - 5, y, area.left() - 1, y);
        p.drawText(QRect(16, y - 7, kLeft - 22, 14), Qt::AlignRight | Qt::AlignVCenter,
                   QString::number(newest - wf.timeOfAge(age), 'f', 2));
    }
}

void WaterfallWidget::drawColourBar(QPainter &p, const QRect &area) const
{
    const WaterfallBuffer &wf = m_data->waterfall();
    const QRect bar(area.right() + 8, area.top(), 12, area.height());
    for (int y = 0; y < bar.height(); ++y) {
        const int index = 255 - y * 255 / std::max(1, bar.height() - 1);
        p.setPen(QColor::fromRgb(wf.table()[index]));
        p.drawLine(bar.left(), bar.top() + y, bar.right(), bar.top() + y);
    }
    p.setPen(palette().windowText().color());
    p.drawText(QRect(bar.right() + 2, bar.top(), kRight - 22, 14), Qt::AlignLeft, QString::number(wf.highDb(), 'f', 0));
    p.drawText(QRect(bar.right() + 2, bar.bottom() - 14, kRight - 22, 14), Qt::AlignLeft, QString::number(wf.lowDb(), 'f', 0));
    p.drawText(QRect(bar.right() + 2, bar.center().y() - 7, kRight - 22, 14), Qt::AlignLeft, tr("dB"));
}

QString WaterfallWidget::readoutAt(const QPoint &pos) const
{
    const QRect area = imageArea();
    const WaterfallBuffer &wf = m_data->waterfall();
    if (!area.contains(pos) || wf.width() < 2 || wf.rows() == 0)
        return {};
    const double full = fullRangeM();
    const double to = m_toM > 0 ? m_toM : full;
    const double range = m_fromM + (pos.x() - area.left()) * (to - m_fromM) / area.width();
    const int age = static_cast<int>((pos.y() - area.top()) * static_cast<double>(wf.history()) / area.height());
    const int bin = static_cast<int>(std::lround(range / m_data->binM()));
    const float level = wf.levelAt(age, bin);
    if (!(level == level))
        return tr("%1 m, no data").arg(range, 0, 'f', 2);
    return tr("%1 m, %2 s ago, %3 dB").arg(range, 0, 'f', 2).arg(wf.timeOfAge(0) - wf.timeOfAge(age), 0, 'f', 2).arg(level, 0, 'f', 1);
}

void WaterfallWidget::mouseMoveEvent(QMouseEvent *event)
{
    m_mouse = event->pos();
    if (m_dragging) {
        const double span = m_dragToM - m_dragFromM;
        const double shift = -(event->pos().x() - m_dragStart.x()) * span / std::max(1, imageArea().width());
        const double full = fullRangeM();
        const double from = std::clamp(m_dragFromM + shift, 0.0, std::max(0.0, full - span));
        setRangeView(from, from + span);
    }
    m_readout = readoutAt(event->pos());
    emit readoutChanged(m_readout);
    update();
}

void WaterfallWidget::mousePressEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton)
        return;
    m_dragging = true;
    m_dragStart = event->pos();
    m_dragFromM = m_fromM;
    m_dragToM = m_toM > 0 ? m_toM : fullRangeM();
}

void WaterfallWidget::mouseReleaseEvent(QMouseEvent *)
{
    m_dragging = false;
}

void WaterfallWidget::wheelEvent(QWheelEvent *event)
{
    const QRect area = imageArea();
    const double full = fullRangeM();
    if (full <= 0 || area.width() <= 0)
        return;
    const double to = m_toM > 0 ? m_toM : full;
    const double at = m_fromM + (event->position().x() - area.left()) * (to - m_fromM) / area.width();
    const double factor = event->angleDelta().y() > 0 ? 0.8 : 1.25;
    setRangeView(at - (at - m_fromM) * factor, at + (to - at) * factor);
}

void WaterfallWidget::keyPressEvent(QKeyEvent *event)
{
    if (event->key() == Qt::Key_R || event->key() == Qt::Key_Home) {
        resetView();
        return;
    }
    QWidget::keyPressEvent(event);
}

void WaterfallWidget::leaveEvent(QEvent *)
{
    m_mouse = QPoint(-1, -1);
    m_readout.clear();
    emit readoutChanged(m_readout);
    update();
}

} // namespace radar::widgets
