#include "mapviewport.h"

#include <algorithm>
#include <cmath>

namespace radar::widgets {

void MapViewport::setScale(double pixelsPerMetre)
{
    if (std::isfinite(pixelsPerMetre))
        m_scale = std::clamp(pixelsPerMetre, kMinScale, kMaxScale);
}

QPointF MapViewport::toScreen(const QPointF &w) const
{
    return {m_size.width() / 2 + (w.x() - m_centre.x()) * m_scale,
            m_size.height() / 2 - (w.y() - m_centre.y()) * m_scale};
}

QPointF MapViewport::toWorld(const QPointF &s) const
{
    return {m_centre.x() + (s.x() - m_size.width() / 2) / m_scale,
            m_centre.y() - (s.y() - m_size.height() / 2) / m_scale};
}

QRectF MapViewport::toScreen(const QRectF &w) const
{
    const QPointF topLeft = toScreen(QPointF(w.left(), w.top() + w.height()));
    return {topLeft, QSizeF(w.width() * m_scale, w.height() * m_scale)};
}

QRectF MapViewport::visibleWorld() const
{
    const QPointF a = toWorld({0, m_size.height()}), b = toWorld({m_size.width(), 0});
    return {a, b};
}

void MapViewport::zoomAt(const QPointF &screen, double factor)
{
    if (!(factor > 0) || !std::isfinite(factor))
        return;
    const QPointF anchor = toWorld(screen);
    setScale(m_scale * factor);
    // Put the anchor back under the cursor: centre = anchor - (screen - half) / scale.
    m_centre = {anchor.x() - (screen.x() - m_size.width() / 2) / m_scale,
                anchor.y() + (screen.y() - m_size.height() / 2) / m_scale};
}

void MapViewport::panBy(const QPointF &d)
{
    m_centre = {m_centre.x() - d.x() / m_scale, m_centre.y() + d.y() / m_scale};
}

void MapViewport::fit(const QRectF &world, double marginPx)
{
    if (!(world.width() > 0) || !(world.height() > 0))
        return;
    const double w = std::max(1.0, m_size.width() - 2 * marginPx), h = std::max(1.0, m_size.height() - 2 * marginPx);
    setScale(std::min(w / world.width(), h / world.height()));
    m_centre = world.center();
}

} // namespace radar::widgets
