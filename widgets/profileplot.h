#pragma once
// The range profile: level in dB (or linear) against range in metres, with average, peak and
// min hold traces, the measurable band shaded, detections marked at their refined range, a
// cursor readout and markers A/B. A and B keys place a marker at the cursor, R resets the view.

#include "plotbase.h"
#include "profilemath.h"

namespace radar::widgets {

class LiveData;

struct ProfileDisplay {
    LevelScale scale = LevelScale::Db;
    bool average = true;
    bool peakHold = false;
    bool minHold = false;
    double referenceDb = 0.0;    // top of the level axis
    double dynamicRangeDb = 100.0;
};

class ProfilePlot : public PlotBase {
    Q_OBJECT
public:
    explicit ProfilePlot(LiveData *data, QWidget *parent = nullptr);

    void setDisplay(const ProfileDisplay &display);
    const ProfileDisplay &display() const { return m_display; }
    void refresh() override;
    void resetView() override;

    void setMarker(int which, double rangeM); // 0 = A, 1 = B
    void clearMarkers();
    const Marker &marker(int which) const { return m_markers[which & 1]; }
    QString cursorText() const { return m_cursorText; }
    int shownDetections() const { return m_shownDetections; }

signals:
    void readoutChanged(const QString &text);

protected:
    void keyPressEvent(QKeyEvent *event) override;

private:
    void rebuildConfiguration();
    void setTrace(QCPGraph *graph, const std::vector<float> &db, bool visible);
    void updateDetections();
    void updateMarkers();
    void updateCursor(double rangeM);
    void showMenu(const QPoint &pos);

    LiveData *m_data;
    ProfileDisplay m_display;
    std::uint64_t m_shownRevision = 0;
    std::uint64_t m_shownConfig = 0;
    QCPGraph *m_live = nullptr;
    QCPGraph *m_average = nullptr;
    QCPGraph *m_peak = nullptr;
    QCPGraph *m_min = nullptr;
    QCPGraph *m_detections = nullptr;
    std::vector<QCPItemText *> m_labels;
    QCPItemRect *m_belowBand = nullptr;
    QCPItemRect *m_aboveBand = nullptr;
    QCPItemStraightLine *m_markerLines[2] = {nullptr, nullptr};
    QCPItemText *m_readout = nullptr;
    Marker m_markers[2];
    double m_cursorRangeM = -1;
    QString m_cursorText;
    int m_shownDetections = 0;
    QVector<QCPGraphData> m_points;
};

} // namespace radar::widgets
