#include "plotbase.h"

namespace radar::widgets {

PlotBase::PlotBase(QWidget *parent)
    : QCustomPlot(parent)
{
    setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    axisRect()->setRangeDrag(Qt::Horizontal | Qt::Vertical);
    axisRect()->setRangeZoom(Qt::Horizontal);
    // Antialiased thousands of points cost more than the whole rest of a frame.
    setNotAntialiasedElements(QCP::aeAll);
    setAntialiasedElement(QCP::aeItems, false);
    // A replot marks the plot for the window's next paint (update()) instead of painting and
    // flushing it there and then (repaint(), QCustomPlot's default): the display tick's plots
    // and map then reach the screen in one flush, not one each.
    setPlottingHint(QCP::phImmediateRefresh, false);
    setFocusPolicy(Qt::StrongFocus);
    setBackground(QColor(250, 250, 250));
    styleAxis(xAxis);
    styleAxis(yAxis);
    setMinimumSize(240, 140);
}

void PlotBase::styleAxis(QCPAxis *axis)
{
    axis->grid()->setPen(QPen(QColor(210, 210, 210), 0, Qt::DotLine));
}

void PlotBase::keyPressEvent(QKeyEvent *event)
{
    if (event->key() == Qt::Key_R || event->key() == Qt::Key_Home) {
        resetView();
        replot(rpQueuedReplot);
        return;
    }
    QCustomPlot::keyPressEvent(event);
}

void PlotBase::wheelEvent(QWheelEvent *event)
{
    // Ctrl+wheel zooms the level axis, plain wheel the horizontal one.
    axisRect()->setRangeZoom(event->modifiers() & Qt::ControlModifier ? Qt::Vertical : Qt::Horizontal);
    QCustomPlot::wheelEvent(event);
}

void PlotBase::paintEvent(QPaintEvent *event)
{
    ++m_paints;
    QCustomPlot::paintEvent(event);
}

} // namespace radar::widgets
