#include "maptilecache.h"

#include "mapcolors.h"

#include <QPainter>

#include <algorithm>

namespace radar::widgets {

using mapping::CellBox;
using mapping::MapSnapshot;

namespace {

QImage grown(const QImage &old, QImage::Format format, int w, int h, QRgb fill, const QPoint &oldAt)
{
    QImage img(w, h, format);
    img.fill(fill);
    if (!old.isNull()) {
        QPainter p(&img);
        p.setCompositionMode(QPainter::CompositionMode_Source);
        p.drawImage(oldAt, old);
    }
    return img;
}

} // namespace

void MapTileCache::clear()
{
    m_bounds = {};
    m_occupancy = m_pMin = m_scanned = QImage();
    m_hasPMin = false;
    m_bins = 1;
    m_tilesDrawn = 0;
}

QRectF MapTileCache::worldRect() const
{
    if (empty())
        return {};
    return {m_bounds.x0 * m_res, m_bounds.y0 * m_res, (m_bounds.x1 - m_bounds.x0 + 1) * m_res,
            (m_bounds.y1 - m_bounds.y0 + 1) * m_res};
}

void MapTileCache::setBounds(const CellBox &b, double resolutionM)
{
    if (b.empty())
        return;
    CellBox n = b;
    if (!empty())
        n = {std::min(b.x0, m_bounds.x0), std::min(b.y0, m_bounds.y0), std::max(b.x1, m_bounds.x1),
             std::max(b.y1, m_bounds.y1)};
    m_res = resolutionM;
    if (!empty() && n.x0 == m_bounds.x0 && n.y0 == m_bounds.y0 && n.x1 == m_bounds.x1 && n.y1 == m_bounds.y1)
        return;
    const int w = n.x1 - n.x0 + 1, h = n.y1 - n.y0 + 1;
    // The old image's top-left pixel is world cell (old x0, old y1).
    const QPoint at = empty() ? QPoint() : QPoint(m_bounds.x0 - n.x0, n.y1 - m_bounds.y1);
    m_occupancy = grown(m_occupancy, QImage::Format_RGB32, w, h, MapColors::kUnknown, at);
    m_pMin = grown(m_pMin, QImage::Format_ARGB32_Premultiplied, w, h, 0, at);
    m_scanned = grown(m_scanned, QImage::Format_ARGB32_Premultiplied, w, h, 0, at);
    m_bounds = n;
}

void MapTileCache::blank(const CellBox &c)
{
    for (int cy = c.y0; cy <= c.y1; ++cy) {
        const int y = m_bounds.y1 - cy, x = c.x0 - m_bounds.x0, n = c.x1 - c.x0 + 1;
        std::fill_n(reinterpret_cast<QRgb *>(m_occupancy.scanLine(y)) + x, n, MapColors::kUnknown);
        std::fill_n(reinterpret_cast<QRgb *>(m_pMin.scanLine(y)) + x, n, 0u);
        std::fill_n(reinterpret_cast<QRgb *>(m_scanned.scanLine(y)) + x, n, 0u);
    }
}

void MapTileCache::drawTile(const MapSnapshot &s, const CellBox &tileIn)
{
    if (empty())
        return;
    const CellBox tile{std::max(tileIn.x0, m_bounds.x0), std::max(tileIn.y0, m_bounds.y0),
                       std::min(tileIn.x1, m_bounds.x1), std::min(tileIn.y1, m_bounds.y1)};
    if (tile.empty())
        return;
    ++m_tilesDrawn;
    m_hasPMin = m_hasPMin || !s.pMin.empty();
    m_bins = std::max(1, s.directionBins);
    const CellBox in{std::max(tile.x0, s.originX), std::max(tile.y0, s.originY),
                     std::min(tile.x1, s.originX + s.width - 1), std::min(tile.y1, s.originY + s.height - 1)};
    if (in.empty() || s.occupancy.empty() || in.x0 != tile.x0 || in.y0 != tile.y0 || in.x1 != tile.x1 || in.y1 != tile.y1)
        blank(tile);
    if (in.empty() || s.occupancy.empty())
        return;
    const MapColors &lut = MapColors::instance();
    const bool dirs = !s.directions.empty(), bound = !s.pMin.empty();
    const int n = in.x1 - in.x0 + 1, x = in.x0 - m_bounds.x0;
    for (int cy = in.y0; cy <= in.y1; ++cy) {
        const int y = m_bounds.y1 - cy;
        const std::size_t i0 = s.index(in.x0 - s.originX, cy - s.originY);
        QRgb *occ = reinterpret_cast<QRgb *>(m_occupancy.scanLine(y)) + x;
        QRgb *pmin = reinterpret_cast<QRgb *>(m_pMin.scanLine(y)) + x;
        QRgb *scan = reinterpret_cast<QRgb *>(m_scanned.scanLine(y)) + x;
        for (int k = 0; k < n; ++k) {
            const std::size_t i = i0 + k;
            const int seen = dirs ? s.directions[i] : 0;
            occ[k] = lut.occupancy(s.occupancy[i], seen > 0);
            pmin[k] = bound ? lut.pMin(s.pMin[i], seen > 0) : 0;
            scan[k] = lut.scanned(seen, m_bins);
        }
    }
}

} // namespace radar::widgets
