#pragma once
// Where the map's legend goes and how big it is, apart from painting it. A small view (the Map
// dock squeezed onto a laptop screen) would be half covered by the legend of every visible
// layer, so there it folds to one "Legend" button at the top right; a click on that button
// opens or folds it whatever the size (the user's choice then holds).

#include <QCoreApplication>
#include <QFont>
#include <QRectF>
#include <QSizeF>
#include <QString>

#include <vector>

namespace radar::widgets {

class MapLegend {
    Q_DECLARE_TR_FUNCTIONS(radar::widgets::MapLegend)
public:
    enum class Mode { Auto, Open, Folded };

    struct Layout {
        bool open = false;
        QRectF button;   // the title, always shown when there are rows: click to open / fold
        QRectF box;      // the whole legend as drawn (the button alone when folded)
        double rowHeight = 0, swatch = 0, pad = 0, textWidth = 0;
        double firstRowTop = 0; // open: the first row's top
    };

    // The legend's font: a little smaller than the view's, so it covers less of the map.
    static QFont font(const QFont &viewFont);
    static QString title(bool open);
    // The layout for these row texts in a view of `viewSize` (empty rows: nothing).
    static Layout layout(const std::vector<QString> &rowTexts, const QSizeF &viewSize, const QFont &font, Mode mode);
    // The mode after a click on the button of a legend shown open (or not).
    static Mode toggled(bool wasOpen) { return wasOpen ? Mode::Folded : Mode::Open; }

    // Auto mode folds the legend when open it would take more than these parts of the view.
    static constexpr double kMaxWidthPart = 0.45;
    static constexpr double kMaxHeightPart = 0.5;
};

} // namespace radar::widgets
