#pragma once
// Colour lookup tables for the waterfall: 256 opaque entries so that colouring a row is one
// table look-up per bin.

#include <QRgb>
#include <QString>
#include <QStringList>

#include <array>

namespace radar::widgets {

enum class ColorMapKind { Viridis, Turbo, Grey };

using ColorTable = std::array<QRgb, 256>;

ColorTable makeColorTable(ColorMapKind kind);
QStringList colorMapNames(); // translated, in enum order

} // namespace radar::widgets
