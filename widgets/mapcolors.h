#pragma once
// The map view's colour lookup tables. Occupancy uses core's occupancyColour, the rule of
// radar-map's PNG, so the view and the PNG agree (to one level of rounding): the table is indexed
// linearly in confidence below p = 1/2 and in sqrt((p - 1/2) / (1/2)) above it, the variable
// the PNG's darkening is linear in, so no entry spans more than a fraction of a level. The
// overlays (p_min, scanned directions) are translucent ramps, transparent where nothing was seen.

#include <QRgb>

#include <algorithm>
#include <array>
#include <cmath>

namespace radar::widgets {

class MapColors {
public:
    static constexpr int kHalf = 1024;        // entries per half of the occupancy table
    static constexpr QRgb kUnknown = 0xff969696; // grey 150, as the PNG
    static constexpr double kPMinTop = 0.5;   // p_min ramp from 0 to this
    static constexpr int kOverlayAlpha = 190;

    static const MapColors &instance();

    QRgb occupancy(float p, bool observed) const
    {
        if (!observed || !(p == p))
            return kUnknown;
        if (p < 0.5f) {
            const float t = std::min(1.0f, (0.5f - p) * 2.0f);
            return m_free[static_cast<int>(t * (kHalf - 1) + 0.5f)];
        }
        const float u = std::sqrt(std::min(1.0f, (p - 0.5f) * 2.0f));
        return m_occupied[static_cast<int>(u * (kHalf - 1) + 0.5f)];
    }
    // Premultiplied ARGB; transparent for cells never scanned.
    QRgb pMin(float pMin, bool observed) const
    {
        if (!observed || !(pMin == pMin))
            return 0;
        const float t = std::clamp(pMin / static_cast<float>(kPMinTop), 0.0f, 1.0f);
        return m_pMin[static_cast<int>(t * 255 + 0.5f)];
    }
    QRgb scanned(int bins, int directionBins) const
    {
        if (bins <= 0)
            return 0;
        const int top = std::max(1, directionBins);
        return m_scanned[std::min(255, (std::min(bins, top) * 255) / top)];
    }
    // Straight (not premultiplied) colours for legends.
    QRgb pMinLegend(double t) const;
    QRgb scannedLegend(double t) const;

private:
    MapColors();
    std::array<QRgb, kHalf> m_free{}, m_occupied{};
    std::array<QRgb, 256> m_pMin{}, m_scanned{};
    std::array<QRgb, 256> m_pMinStraight{}, m_scannedStraight{};
};

} // namespace radar::widgets
