#include "qualityimage.h"

#include <algorithm>
#include <cmath>

namespace radar::mapping {

namespace {

// Fills the k x k pixels of cell (col, row) of the map (row 0 south, image row 0 north).
void paintCell(RgbImage &img, const MapSnapshot &m, int k, int col, int row, const std::uint8_t c[3])
{
    if (row < 0 || col < 0 || row >= m.height || col >= m.width)
        return;
    const int py = (m.height - 1 - row) * k;
    for (int dy = 0; dy < k; ++dy)
        for (int dx = 0; dx < k; ++dx)
            img.set(col * k + dx, py + dy, c[0], c[1], c[2]);
}

// The cell that holds world point (x, y) metres, and `grow` cells around it.
void mark(RgbImage &img, const MapSnapshot &m, int k, double x, double y, int grow, const std::uint8_t c[3])
{
    const int col = static_cast<int>(std::floor(x / m.resolution)) - m.originX;
    const int row = static_cast<int>(std::floor(y / m.resolution)) - m.originY;
    for (int r = row - grow; r <= row + grow; ++r)
        for (int cc = col - grow; cc <= col + grow; ++cc)
            paintCell(img, m, k, cc, r, c);
}

// The part of the map worth looking at: the true surfaces and every occupied cell, a metre
// around (a drive's map is mostly the free space seen through walls).
MapSnapshot cropToInterest(const MapSnapshot &m, const GroundTruth &truth, const QualityOptions &o)
{
    int c0 = m.width, c1 = -1, r0 = m.height, r1 = -1;
    auto take = [&](int c, int r) {
        c0 = std::min(c0, c);
        c1 = std::max(c1, c);
        r0 = std::min(r0, r);
        r1 = std::max(r1, r);
    };
    for (const Surface &s : truth)
        for (const auto &[x, y] : {std::pair{s.ax, s.ay}, std::pair{s.bx, s.by}})
            take(static_cast<int>(std::floor(x / m.resolution)) - m.originX,
                 static_cast<int>(std::floor(y / m.resolution)) - m.originY);
    for (int row = 0; row < m.height; ++row)
        for (int col = 0; col < m.width; ++col)
            if (m.occupancy[m.index(col, row)] > o.occupiedThresh)
                take(col, row);
    const int margin = static_cast<int>(std::ceil(1.0 / m.resolution));
    c0 = std::max(0, c0 - margin);
    r0 = std::max(0, r0 - margin);
    c1 = std::min(m.width - 1, c1 + margin);
    r1 = std::min(m.height - 1, r1 + margin);
    if (c1 < c0 || r1 < r0)
        return m;
    MapSnapshot out;
    out.resolution = m.resolution;
    out.directionBins = m.directionBins;
    out.originX = m.originX + c0;
    out.originY = m.originY + r0;
    out.width = c1 - c0 + 1;
    out.height = r1 - r0 + 1;
    out.occupancy.resize(out.cells());
    const bool dirs = !m.directions.empty();
    if (dirs)
        out.directions.resize(out.cells());
    for (int row = 0; row < out.height; ++row)
        for (int col = 0; col < out.width; ++col) {
            const std::size_t from = m.index(col + c0, row + r0), to = out.index(col, row);
            out.occupancy[to] = m.occupancy[from];
            if (dirs)
                out.directions[to] = m.directions[from];
        }
    return out;
}

} // namespace

RgbImage qualityImage(const MapSnapshot &full, const GroundTruth &truth, const MapQuality &quality,
                      const QualityOptions &o, int scale)
{
    const MapSnapshot m = cropToInterest(full, truth, o);
    const int k = std::max(1, scale);
    RgbImage img(m.width * k, m.height * k);
    for (int row = 0; row < m.height; ++row)
        for (int col = 0; col < m.width; ++col)
            paintCell(img, m, k, col, row, m.observed(m.index(col, row)) ? kSeenCell : kUnseenCell);
    // The truth first, so that a mapped cell on it shows.
    for (const Surface &s : truth) {
        const int n = std::max(1, static_cast<int>(std::ceil(2 * s.length() / m.resolution)));
        for (int i = 0; i <= n; ++i) {
            const double t = double(i) / n;
            mark(img, m, k, s.ax + t * (s.bx - s.ax), s.ay + t * (s.by - s.ay), 0, kTruthLine);
        }
    }
    for (int row = 0; row < m.height; ++row)
        for (int col = 0; col < m.width; ++col) {
            if (!(m.occupancy[m.index(col, row)] > o.occupiedThresh))
                continue;
            const bool isTrue = nearTruth(truth, o, m.cellCentreX(col), m.cellCentreY(row));
            paintCell(img, m, k, col, row, isTrue ? kTrueCell : kFalseCell);
        }
    // Missed points last and a cell larger: a few of them along a wall are what recall lost.
    for (const auto &[x, y] : quality.missedPoints)
        mark(img, m, k, x, y, 1, kMissedPoint);
    return img;
}

} // namespace radar::mapping
