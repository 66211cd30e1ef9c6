#include "tilelog.h"

#include <algorithm>

namespace radar::mapping {

namespace {

int floorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

} // namespace

TileLog::TileLog(int tileCells) : m_tile(std::max(1, tileCells)) {}

void TileLog::follow(const MapGrid &grid)
{
    if (grid.width() <= 0 || grid.height() <= 0)
        return;
    const int tx0 = floorDiv(grid.originX(), m_tile), ty0 = floorDiv(grid.originY(), m_tile);
    const int tw = floorDiv(grid.originX() + grid.width() - 1, m_tile) - tx0 + 1;
    const int th = floorDiv(grid.originY() + grid.height() - 1, m_tile) - ty0 + 1;
    if (tx0 == m_tx0 && ty0 == m_ty0 && tw == m_tw && th == m_th)
        return;
    std::vector<std::uint64_t> stamp(static_cast<std::size_t>(tw) * th, 0);
    for (int row = 0; row < m_th; ++row)
        for (int col = 0; col < m_tw; ++col) {
            const int x = m_tx0 + col - tx0, y = m_ty0 + row - ty0;
            if (x >= 0 && y >= 0 && x < tw && y < th) // the grid never shrinks; kept for safety
                stamp[static_cast<std::size_t>(y) * tw + x] = m_stamp[static_cast<std::size_t>(row) * m_tw + col];
        }
    m_stamp.swap(stamp);
    m_tx0 = tx0;
    m_ty0 = ty0;
    m_tw = tw;
    m_th = th;
}

void TileLog::mark(const CellBox &cells, std::uint64_t version)
{
    if (cells.empty() || m_tw == 0)
        return;
    const int x0 = std::max(floorDiv(cells.x0, m_tile), m_tx0), x1 = std::min(floorDiv(cells.x1, m_tile), m_tx0 + m_tw - 1);
    const int y0 = std::max(floorDiv(cells.y0, m_tile), m_ty0), y1 = std::min(floorDiv(cells.y1, m_tile), m_ty0 + m_th - 1);
    for (int ty = y0; ty <= y1; ++ty)
        for (int tx = x0; tx <= x1; ++tx)
            m_stamp[static_cast<std::size_t>(ty - m_ty0) * m_tw + (tx - m_tx0)] = version;
}

MapChanges TileLog::since(std::uint64_t readerVersion, std::uint64_t now) const
{
    MapChanges c;
    c.version = now;
    c.tileCells = m_tile;
    if (m_tw == 0)
        return c;
    c.bounds = {m_tx0 * m_tile, m_ty0 * m_tile, (m_tx0 + m_tw) * m_tile - 1, (m_ty0 + m_th) * m_tile - 1};
    for (int row = 0; row < m_th; ++row)
        for (int col = 0; col < m_tw; ++col)
            if (m_stamp[static_cast<std::size_t>(row) * m_tw + col] > readerVersion) {
                const int x = (m_tx0 + col) * m_tile, y = (m_ty0 + row) * m_tile;
                c.tiles.push_back({x, y, x + m_tile - 1, y + m_tile - 1});
            }
    return c;
}

} // namespace radar::mapping
