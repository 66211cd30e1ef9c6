#pragma once
// Paints the waterfall: range across, time down (newest on top), from the WaterfallBuffer's
// ring image in two drawImage calls. Wheel zooms the range, drag pans it, R resets it; the
// cursor readout names range, time and level under the mouse.

#include <QWidget>

namespace radar::widgets {

class LiveData;

class WaterfallWidget : public QWidget {
    Q_OBJECT
public:
    explicit WaterfallWidget(LiveData *data, QWidget *parent = nullptr);

    void refresh();      // repaints when new rows arrived
    void resetView();
    void setRangeView(double fromM, double toM);
    double viewFromM() const { return m_fromM; }
    double viewToM() const { return m_toM; }
    std::uint64_t paintCount() const { return m_paints; }
    QString readout() const { return m_readout; }

    // Readout at a widget position (empty outside the image area).
    QString readoutAt(const QPoint &pos) const;

signals:
    void readoutChanged(const QString &text);

protected:
    void paintEvent(QPaintEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void leaveEvent(QEvent *event) override;

private:
    QRect imageArea() const;
    double fullRangeM() const;
    void drawRangeAxis(QPainter &p, const QRect &area) const;
    void drawTimeAxis(QPainter &p, const QRect &area) const;
    void drawColourBar(QPainter &p, const QRect &area) const;

    LiveData *m_data;
    double m_fromM = 0;
    double m_toM = 0; // 0 = the whole trace
    std::uint64_t m_shownPushed = 0;
    std::uint64_t m_paints = 0;
    QPoint m_dragStart;
    double m_dragFromM = 0, m_dragToM = 0;
    bool m_dragging = false;
    QString m_readout;
    QPoint m_mouse{-1, -1};
};

} // namespace radar::widgets
