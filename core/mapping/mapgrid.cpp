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

bool MapGrid::ensure(const CellBox &box)
{
    if (box.empty())
        return false;
    int x0 = box.x0, y0 = box.y0, x1 = box.x1, y1 = box.y1;
    if (m_w > 0) {
        if (contains(x0, y0) && contains(x1, y1))
            return false;
        x0 = std::min(x0, m_ox);
        y0 = std::min(y0, m_oy);
        x1 = std::max(x1, m_ox + m_w - 1);
        y1 = std::max(y1, m_oy + m_h - 1);
    }
    const int tx0 = floorDiv(x0, m_tile) * m_tile, ty0 = floorDiv(y0, m_tile) * m_tile;
    const int tx1 = (floorDiv(x1, m_tile) + 1) * m_tile, ty1 = (floorDiv(y1, m_tile) + 1) * m_tile;
    const int w = tx1 - tx0, h = ty1 - ty0;
    regrow(m_p, m_initial, tx0, ty0, w, h);
    if (m_layers & Normals) {
        regrow(m_nx, 0.0f, tx0, ty0, w, h);
        regrow(m_ny, 0.0f, tx0, ty0, w, h);
    }
    if (m_layers & AMax)
        regrow(m_amax, kNoReturn, tx0, ty0, w, h);
    if (m_layers & Scanned)
        regrow(m_bits, std::uint16_t{0}, tx0, ty0, w, h);
    if (m_layers & PMin)
        regrow(m_pmin, 0.0f, tx0, ty0, w, h);
    m_ox = tx0;
    m_oy = ty0;
    m_w = w;
    m_h = h;
    return true;
}

} // namespace radar::mapping
