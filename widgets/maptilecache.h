#pragma once
// The map view's pictures of the map: one image per raster layer (occupancy, p_min, scanned
// directions) at one pixel per cell, northernmost row on top, recoloured tile by tile from the
// engine's snapshots. Growth of the map keeps what is drawn (the grid's tiles keep their world
// place), so only the tiles the engine reports as changed are ever redrawn.

#include "mapgrid.h"
#include "mapsnapshot.h"

#include <QImage>
#include <QRectF>

#include <cstdint>

namespace radar::widgets {

class MapTileCache {
public:
    void clear();
    // Grows the images to the world cells of `bounds` (never shrinks), keeping their pixels.
    void setBounds(const mapping::CellBox &bounds, double resolutionM);
    // Recolours the cells of `tile` from `s`; cells of the tile outside `s` become unknown.
    void drawTile(const mapping::MapSnapshot &s, const mapping::CellBox &tile);

    bool empty() const { return m_bounds.empty(); }
    const mapping::CellBox &bounds() const { return m_bounds; }
    double resolution() const { return m_res; }
    QRectF worldRect() const; // metres, y up
    const QImage &occupancy() const { return m_occupancy; }
    const QImage &pMin() const { return m_pMin; }
    const QImage &scanned() const { return m_scanned; }
    bool hasPMin() const { return m_hasPMin; }
    int directionBins() const { return m_bins; }
    std::uint64_t tilesDrawn() const { return m_tilesDrawn; }

private:
    void blank(const mapping::CellBox &cells); // unknown / transparent

    mapping::CellBox m_bounds;
    double m_res = 0.05;
    QImage m_occupancy, m_pMin, m_scanned;
    bool m_hasPMin = false;
    int m_bins = 1;
    std::uint64_t m_tilesDrawn = 0;
};

} // namespace radar::widgets
