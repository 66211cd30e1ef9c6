#pragma once
// The thesis' map representation (5.3): six dense 2D arrays over the same cells - occupancy
// p(O), normal x and y, the return a_max that set the normal, the scanned-direction bit set and
// the lower bound p_min. Cell (i, j) covers world [i*res, (i+1)*res) x [j*res, (j+1)*res), so a
// cell's place never depends on the array size: the arrays grow in whole tiles (aligned to
// multiples of the tile size) when the drive leaves the bounds, and growth copies what is
// mapped to the same world cells. Row 0 is the southernmost row.
//
// Memory: 4 (p) + 4 + 4 (normal) + 4 (a_max) + 2 (bits) + 4 (p_min) = 22 bytes per cell with
// all layers; 100 m x 100 m at 5 cm = 4 M cells = 88 MB. The baseline keeps only occupancy and
// bits (6 bytes per cell).

#include <algorithm>
#include <cstdint>
#include <vector>

namespace radar::mapping {

struct CellBox {
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1; // inclusive world cell indices; empty when x1 < x0
    bool empty() const { return x1 < x0 || y1 < y0; }
};

class MapGrid {
public:
    enum Layers : unsigned { Occupancy = 1, Normals = 2, AMax = 4, Scanned = 8, PMin = 16, All = 31 };

    MapGrid(double resolutionM, int tileCells, unsigned layers, float initialOccupancy);

    double resolution() const { return m_res; }
    int tileCells() const { return m_tile; }
    unsigned layers() const { return m_layers; }
    int originX() const { return m_ox; } // world cell index of column 0
    int originY() const { return m_oy; } // world cell index of row 0
    int width() const { return m_w; }
    int height() const { return m_h; }
    std::size_t cellCount() const { return static_cast<std::size_t>(m_w) * m_h; }
    std::size_t bytesPerCell() const;
    static std::size_t bytesPerCell(unsigned layers);

    int worldCell(double coordinate) const; // floor(coordinate / resolution)
    bool contains(int cx, int cy) const
    {
        return cx >= m_ox && cy >= m_oy && cx < m_ox + m_w && cy < m_oy + m_h;
    }
    // Local array index of world cell (cx, cy); the cell must be contained.
    std::size_t index(int cx, int cy) const
    {
        return static_cast<std::size_t>(cy - m_oy) * m_w + static_cast<std::size_t>(cx - m_ox);
    }

    // The grid's cells that overlap the world box [x0, x1] x [y0, y1] (metres); empty when
    // none do.
    CellBox cellsWithin(double x0, double y0, double x1, double y1) const
    {
        return {std::max(m_ox, worldCell(x0)), std::max(m_oy, worldCell(y0)), std::min(m_ox + m_w - 1, worldCell(x1)),
                std::min(m_oy + m_h - 1, worldCell(y1))};
    }
    bool covers(const CellBox &box) const
    {
        return box.empty() || (m_w > 0 && contains(box.x0, box.y0) && contains(box.x1, box.y1));
    }
    // Grows (never shrinks) to whole tiles covering `box`. Returns true if the arrays changed.
    // One layer at a time, so the peak memory is the map plus one new layer.
    bool ensure(const CellBox &box);
    // The grid ensure(box) would make, as a new grid; this one is only read (so another
    // thread may read it meanwhile). The peak memory is both grids.
    MapGrid grownTo(const CellBox &box) const;
    // The cell count ensure(box) would lead to (for refusing a growth beyond a memory limit).
    std::size_t cellsAfterGrowth(const CellBox &box) const;

    float initialOccupancy() const { return m_initial; }
    std::vector<float> &occupancy() { return m_p; }
    std::vector<float> &normalX() { return m_nx; }
    std::vector<float> &normalY() { return m_ny; }
    std::vector<float> &aMax() { return m_amax; }
    std::vector<std::uint16_t> &scanned() { return m_bits; }
    std::vector<float> &pMin() { return m_pmin; }
    const std::vector<float> &occupancy() const { return m_p; }
    const std::vector<float> &normalX() const { return m_nx; }
    const std::vector<float> &normalY() const { return m_ny; }
    const std::vector<float> &aMax() const { return m_amax; }
    const std::vector<std::uint16_t> &scanned() const { return m_bits; }
    const std::vector<float> &pMin() const { return m_pmin; }

    static constexpr float kNoReturn = -1.0e30f; // a_max of a cell no return has reached

private:
    CellBox grownBounds(const CellBox &box) const; // tile-aligned, inclusive
    template <typename T>
    std::vector<T> grownLayer(const std::vector<T> &layer, T fill, const CellBox &g) const;
    // Fills `to`'s layers and bounds with this grid grown to `g`, layer by layer (`to` may be
    // this grid: each layer is replaced before the next is made).
    void growInto(MapGrid &to, const CellBox &g) const;

    double m_res;
    int m_tile;
    unsigned m_layers;
    float m_initial;
    int m_ox = 0, m_oy = 0, m_w = 0, m_h = 0;
    std::vector<float> m_p, m_nx, m_ny, m_amax, m_pmin;
    std::vector<std::uint16_t> m_bits;
};

} // namespace radar::mapping
