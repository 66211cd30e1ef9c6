#pragma once
// A word-wrapped label for texts that change many times a second (counters, a pose): at a given
// width its height only grows. A line that comes and goes ("12 waiting") would otherwise move
// everything laid out around it up and down, and a map view beside it would be resized, refitted
// and repainted outside the display clock each time.

#include <QHash>
#include <QLabel>

namespace radar::widgets {

class SteadyLabel : public QLabel {
    Q_OBJECT

public:
    explicit SteadyLabel(QWidget *parent = nullptr);

    // Layouts size a word-wrapped label by its height for their width.
    int heightForWidth(int width) const override;

    // Forget the heights kept, so a text that became shorter for good gives its lines back.
    void releaseHeight();

private:
    // Tallest height seen per width: layouts ask for several widths while they settle.
    mutable QHash<int, int> m_tallest;
};

} // namespace radar::widgets
