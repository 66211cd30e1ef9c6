#include "steadylabel.h"

#include <algorithm>

namespace radar::widgets {
namespace {
// Widths a layout asks about are few (the dock's width, a minimum); a drag through many widths
// starts the table again rather than growing it.
constexpr int kWidthsKept = 32;
} // namespace

SteadyLabel::SteadyLabel(QWidget *parent)
    : QLabel(parent)
{
    setWordWrap(true);
}

int SteadyLabel::heightForWidth(int width) const
{
    if (m_tallest.size() >= kWidthsKept && !m_tallest.contains(width))
        m_tallest.clear();
    int &tallest = m_tallest[width];
    tallest = std::max(tallest, QLabel::heightForWidth(width));
    return tallest;
}

void SteadyLabel::releaseHeight()
{
    m_tallest.clear();
    updateGeometry();
}

} // namespace radar::widgets
