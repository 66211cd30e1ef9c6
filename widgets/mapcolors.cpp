#include "mapcolors.h"

#include "colormap.h"
#include "mapwriter.h"

#include <QColor>

namespace radar::widgets {

namespace {

QRgb rgbOf(const mapping::CellRgb &c) { return qRgb(c.r, c.g, c.b); }

QRgb translucent(QRgb c) { return qRgba(qRed(c), qGreen(c), qBlue(c), MapColors::kOverlayAlpha); }

} // namespace

const MapColors &MapColors::instance()
{
    static const MapColors colours;
    return colours;
}

MapColors::MapColors()
{
    for (int i = 0; i < kHalf; ++i) {
        const double t = double(i) / (kHalf - 1);
        m_free[i] = rgbOf(mapping::occupancyColour(static_cast<float>(0.5 - 0.5 * t), true));
        m_occupied[i] = rgbOf(mapping::occupancyColour(static_cast<float>(0.5 + 0.5 * t * t), true));
    }
    // Low p_min (confident, scanned from many directions) dark blue, 1/2 yellow: viridis.
    const ColorTable viridis = makeColorTable(ColorMapKind::Viridis);
    const ColorTable turbo = makeColorTable(ColorMapKind::Turbo);
    for (int i = 0; i < 256; ++i) {
        m_pMinStraight[i] = translucent(viridis[i]);
        m_pMin[i] = qPremultiply(m_pMinStraight[i]);
        m_scannedStraight[i] = translucent(turbo[i]);
        m_scanned[i] = qPremultiply(m_scannedStraight[i]);
    }
}

QRgb MapColors::pMinLegend(double t) const { return m_pMinStraight[std::clamp(int(t * 255 + 0.5), 0, 255)]; }

QRgb MapColors::scannedLegend(double t) const { return m_scannedStraight[std::clamp(int(t * 255 + 0.5), 0, 255)]; }

} // namespace radar::widgets
