#include "mapgrid.h"

#include <algorithm>
#include <cmath>

namespace radar::mapping {

namespace {

int floorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

} // namespace

MapGrid::MapGrid(double resolutionM, int tileCells, unsigned layers, float initialOccupancy)
    : m_res(resolutionM), m_tile(std::max(1, tileCells)), m_layers(layers | Occupancy), m_initial(initialOccupancy)
{
}

std::size_t MapGrid::bytesPerCell(unsigned layers)
{
    std::size_t b = 0;
    if (layers & Occupancy) b += sizeof(float);
    if (layers & Normals) b += 2 * sizeof(float);
    if (layers & AMax) b += sizeof(float);
    if (layers & Scanned) b += sizeof(std::uint16_t);
    if (layers & PMin) b += sizeof(float);
    return b;
}

std::size_t MapGrid::bytesPerCell() const { return bytesPerCell(m_layers); }

int MapGrid::worldCell(double coordinate) const
{
    return static_cast<int>(std::floor(coordinate / m_res));
}

template <typename T>
void MapGrid::regrow(std::vector<T> &layer, T fill, int ox, int oy, int w, int h) const
{
    // One layer at a time, so the peak memory is the map plus one new layer.
    std::vector<T> grown(static_cast<std::size_t>(w) * h, fill);
    for (int row = 0; row < m_h; ++row) {
        const auto src = layer.begin() + static_cast<std::ptrdiff_t>(row) * m_w;
        const std::size_t dst = static_cast<std::size_t>(row + m_oy - oy) * w + (m_ox - ox);
        std::copy(src, src + m_w, grown.begin() + static_cast<std::ptrdiff_t>(dst));
    }
    layer.swap(grown);
}

CellBox MapGrid::grownBounds(const CellBox &box) const
{
    int x0 = box.x0, y0 = box.y0, x1 = box.x1, y1 = box.y1;
    if (m_w > 0) {
        x0 = std::min(x0, m_ox);
        y0 = std::min(y0, m_oy);
        x1 = std::max(x1, m_ox + m_w - 1);
        y1 = std::max(y1, m_oy + m_h - 1);
    }
    return {floorDiv(x0, m_tile) * m_tile, floorDiv(y0, m_tile) * m_tile, (floorDiv(x1, m_tile) + 1) * m_tile - 1,
            (floorDiv(y1, m_tile) + 1) * m_tile - 1};
}

std::size_t MapGrid::cellsAfterGrowth(const CellBox &box) const
{
    if (box.empty() || (m_w > 0 && contains(box.x0, box.y0) && contains(box.x1, box.y1)))
        return cellCount();
    const CellBox g = grownBounds(box);
    return static_cast<std::size_t>(g.x1 - g.x0 + 1) * static_cast<std::size_t>(g.y1 - g.y0 + 1);
}

bool MapGrid::ensure(const CellBox &box)
{
    if (box.empty() || (m_w > 0 && contains(box.x0, box.y0) && contains(box.x1, box.y1)))
        return false;
    const CellBox g = grownBounds(box);
    const int w = g.x1 - g.x0 + 1, h = g.y1 - g.y0 + 1;
    regrow(m_p, m_initial, g.x0, g.y0, w, h);
    if (m_layers & Normals) {
        regrow(m_nx, 0.0f, g.x0, g.y0, w, h);
        regrow(m_ny, 0.0f, g.x0, g.y0, w, h);
    }
    if (m_layers & AMax)
        regrow(m_amax, kNoReturn, g.x0, g.y0, w, h);
    if (m_layers & Scanned)
        regrow(m_bits, std::uint16_t{0}, g.x0, g.y0, w, h);
    if (m_layers & PMin)
        regrow(m_pmin, 0.0f, g.x0, g.y0, w, h);
    m_ox = g.x0;
    m_oy = g.y0;
    m_w = w;
    m_h = h;
    return true;
}

} // namespace radar::mapping
