#include "waterfallbuffer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace radar::widgets {

WaterfallBuffer::WaterfallBuffer(int historyRows)
    : m_table(makeColorTable(ColorMapKind::Viridis))
{
    m_history = std::clamp(historyRows, kMinHistory, kMaxHistory);
}

void WaterfallBuffer::setHistory(int rows)
{
    m_history = std::clamp(rows, kMinHistory, kMaxHistory);
    clear();
}

void WaterfallBuffer::clear()
{
    m_rows = 0;
    m_head = 0;
    m_pushed = 0;
    allocate();
}

void WaterfallBuffer::allocate()
{
    if (m_width <= 0) {
        m_image = QImage();
        m_db.clear();
        m_times.clear();
        return;
    }
    // RGB32 is opaque: painting it needs no blending, the cheapest path of the raster engine.
    m_image = QImage(m_width, m_history, QImage::Format_RGB32);
    m_image.fill(QColor(Qt::black));
    m_db.assign(static_cast<std::size_t>(m_width) * m_history, std::numeric_limits<float>::quiet_NaN());
    m_times.assign(m_history, std::numeric_limits<double>::quiet_NaN());
}

void WaterfallBuffer::setLevels(float lowDb, float highDb)
{
    if (!(highDb > lowDb))
        return; // an empty range would divide by zero; the controls keep high above low
    m_low = lowDb;
    m_high = highDb;
    m_scale = 255.0f / (highDb - lowDb);
    for (int age = 0; age < m_rows; ++age)
        colourRow(imageRowOfAge(age));
}

void WaterfallBuffer::setColorMap(ColorMapKind kind)
{
    m_kind = kind;
    m_table = makeColorTable(kind);
    for (int age = 0; age < m_rows; ++age)
        colourRow(imageRowOfAge(age));
}

std::uint8_t WaterfallBuffer::indexOf(float db) const
{
    if (!(db == db))
        return 0;
    const float x = (db - m_low) * m_scale;
    return static_cast<std::uint8_t>(std::clamp(x, 0.0f, 255.0f));
}

void WaterfallBuffer::pushRow(std::span<const float> db, double timeS)
{
    if (db.empty())
        return;
    if (static_cast<int>(db.size()) != m_width) {
        m_width = static_cast<int>(db.size());
        clear();
    }
    m_head = (m_head - 1 + m_history) % m_history;
    std::copy(db.begin(), db.end(), m_db.begin() + static_cast<std::ptrdiff_t>(m_head) * m_width);
    m_times[m_head] = timeS;
    colourRow(m_head);
    m_rows = std::min(m_rows + 1, m_history);
    ++m_pushed;
}

void WaterfallBuffer::colourRow(int imageRow)
{
    auto *line = reinterpret_cast<QRgb *>(m_image.scanLine(imageRow));
    const float *src = m_db.data() + static_cast<std::ptrdiff_t>(imageRow) * m_width;
    for (int i = 0; i < m_width; ++i)
        line[i] = m_table[indexOf(src[i])];
}

std::array<WaterfallBuffer::Slice, 2> WaterfallBuffer::slices() const
{
    if (m_width <= 0)
        return {};
    return {Slice{m_head, m_history - m_head}, Slice{0, m_head}};
}

int WaterfallBuffer::imageRowOfAge(int age) const
{
    if (age < 0 || age >= m_rows)
        return -1;
    return (m_head + age) % m_history;
}

double WaterfallBuffer::timeOfAge(int age) const
{
    const int row = imageRowOfAge(age);
    return row < 0 ? std::numeric_limits<double>::quiet_NaN() : m_times[row];
}

float WaterfallBuffer::levelAt(int age, int bin) const
{
    const int row = imageRowOfAge(age);
    if (row < 0 || bin < 0 || bin >= m_width)
        return std::numeric_limits<float>::quiet_NaN();
    return m_db[static_cast<std::size_t>(row) * m_width + bin];
}

} // namespace radar::widgets
