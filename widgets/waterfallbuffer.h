#pragma once
// The waterfall's data: an opaque QImage used as a ring buffer of colour rows (one row per
// frame, newest on top), coloured through a 256-entry lookup table, plus the dB values and times
// behind it for cursor readout and re-colouring. Painting is two drawImage calls of slices().

#include "colormap.h"

#include <QImage>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace radar::widgets {

class WaterfallBuffer {
public:
    static constexpr int kMinHistory = 16;
    static constexpr int kMaxHistory = 20000;

    explicit WaterfallBuffer(int historyRows = 2000);

    // Both clear the buffer: a different history length or row width cannot keep old rows.
    void setHistory(int rows); // clamped to [kMinHistory, kMaxHistory]
    void clear();

    // Level range mapped onto the table; stored rows are re-coloured.
    void setLevels(float lowDb, float highDb);
    void setColorMap(ColorMapKind kind);

    // A new newest row. A different width than before starts a fresh buffer.
    void pushRow(std::span<const float> db, double timeS);

    int width() const { return m_width; }
    int history() const { return m_history; }
    int rows() const { return m_rows; }              // rows holding data, <= history
    std::uint64_t pushed() const { return m_pushed; } // rows pushed since the last clear
    float lowDb() const { return m_low; }
    float highDb() const { return m_high; }
    ColorMapKind colorMap() const { return m_kind; }
    const ColorTable &table() const { return m_table; }
    const QImage &image() const { return m_image; }

    // The two image slices top to bottom, newest row first; drawn one under the other they
    // show the history in order without copying the image.
    struct Slice {
        int sourceRow = 0;
        int rowCount = 0;
    };
    std::array<Slice, 2> slices() const;

    // age 0 = newest row. Out of range ages give -1 / NaN.
    int imageRowOfAge(int age) const;
    double timeOfAge(int age) const;
    float levelAt(int age, int bin) const;
    std::uint8_t indexOf(float db) const;

private:
    void allocate();
    void colourRow(int imageRow);

    int m_history = 2000;
    int m_width = 0;
    int m_head = 0;
    int m_rows = 0;
    std::uint64_t m_pushed = 0;
    float m_low = -90.0f;
    float m_high = -10.0f;
    float m_scale = 255.0f / 80.0f;
    ColorMapKind m_kind = ColorMapKind::Viridis;
    ColorTable m_table{};
    QImage m_image;
    std::vector<float> m_db;      // history x width, same row order as the image
    std::vector<double> m_times;  // per image row
};

} // namespace radar::widgets
