#pragma once
// Which tiles of the map changed since a reader last looked, so that a live view redraws only
// those instead of the whole map every frame. One stamp per tile of the grid (the engine's
// version after the last change that touched it), kept by world tile index: the grid's growth
// keeps every stamp with its world tile, and new tiles start unchanged (stamp 0).

#include "mapgrid.h"

#include <cstdint>
#include <vector>

namespace radar::mapping {

struct MapChanges {
    std::uint64_t version = 0;  // the engine's version the reader is up to date with afterwards
    int tileCells = 0;          // tile edge in cells (tiles are aligned to multiples of it)
    CellBox bounds;             // the whole map's world cells now; empty before the first measurement
    std::vector<CellBox> tiles; // world cells of each tile changed after the reader's version
};

class TileLog {
public:
    explicit TileLog(int tileCells);

    // Follows the grid's bounds (call after every MapGrid::ensure).
    void follow(const MapGrid &grid);
    // Stamps every tile that overlaps `cells` (clipped to the followed bounds) with `version`.
    void mark(const CellBox &cells, std::uint64_t version);
    // The tiles stamped after `readerVersion`; `now` is the engine's current version.
    MapChanges since(std::uint64_t readerVersion, std::uint64_t now) const;

    int tileCells() const { return m_tile; }

private:
    int m_tile;
    int m_tx0 = 0, m_ty0 = 0, m_tw = 0, m_th = 0; // followed bounds in world tile indices
    std::vector<std::uint64_t> m_stamp;            // row-major, row 0 = southernmost tile row
};

} // namespace radar::mapping
