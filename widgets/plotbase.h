#pragma once
// Common behaviour of the workbench's QCustomPlot plots: drag to pan, wheel to zoom (Ctrl for
// the level axis), R or Home resets the view, and a replot only when refresh() finds new data.

#include <qcustomplot.h>

namespace radar::widgets {

class PlotBase : public QCustomPlot {
    Q_OBJECT
public:
    explicit PlotBase(QWidget *parent = nullptr);

    // Called by the display timer: replots if the data changed since the last call.
    virtual void refresh() = 0;
    virtual void resetView() = 0;

    std::uint64_t paintCount() const { return m_paints; }

protected:
    void keyPressEvent(QKeyEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void paintEvent(QPaintEvent *event) override;
    static void styleAxis(QCPAxis *axis);

private:
    std::uint64_t m_paints = 0;
};

} // namespace radar::widgets
