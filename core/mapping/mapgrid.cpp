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
std::vector<T> MapGrid::grownLayer(const std::vector<T> &layer, T fill, const CellBox &g) const
{
    const int w = g.x1 - g.x0 + 1, h = g.y1 - g.y0 + 1;
    std::vector<T> grown(static_cast<std::size_t>(w) * h, fill);
    if (layer.empty())
        return grown;
    for (int row = 0; row < m_h; ++row) {
        const auto src = layer.begin() + static_cast<std::ptrdiff_t>(row) * m_w;
        const std::size_t dst = static_cast<std::size_t>(row + m_oy - g.y0) * w + (m_ox - g.x0);
        std::copy(src, src + m_w, grown.begin() + static_cast<std::ptrdiff_t>(dst));
    }
    return grown;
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
    if (covers(box))
        return cellCount();
    const CellBox g = grownBounds(box);
    return static_cast<std::size_t>(g.x1 - g.x0 + 1) * static_cast<std::size_t>(g.y1 - g.y0 + 1);
}

bool MapGrid::ensure(const CellBox &box)
{
    if (covers(box))
        return false;
    growInto(*this, grownBounds(box));
    return true;
}

MapGrid MapGrid::grownTo(const CellBox &box) const
{
    if (covers(box))
        return *this;
    MapGrid out(m_res, m_tile, m_layers, m_initial);
    growInto(out, grownBounds(box));
    return out;
}

void MapGrid::growInto(MapGrid &to, const CellBox &g) const
{
    to.m_p = grownLayer(m_p, m_initial, g);
    if (m_layers & Normals) {
        to.m_nx = grownLayer(m_nx, 0.0f, g);
        to.m_ny = grownLayer(m_ny, 0.0f, g);
    }
    if (m_layers & AMax)
        to.m_amax = grownLayer(m_amax, kNoReturn, g);
    if (m_layers & Scanned)
        to.m_bits = grownLayer(m_bits, std::uint16_t{0}, g);
    if (m_layers & PMin)
        to.m_pmin = grownLayer(m_pmin, 0.0f, g);
    // The bounds last: grownLayer reads this grid's old ones (and `to` may be this grid).
    to.m_ox = g.x0;
    to.m_oy = g.y0;
    to.m_w = g.x1 - g.x0 + 1;
    to.m_h = g.y1 - g.y0 + 1;
}

} // namespace radar::mapping
