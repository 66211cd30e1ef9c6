#pragma once
// The IF signal: ADC codes of the newest capture against time, ramp boundaries marked and the
// invalid transition at the start of each ramp shaded.

#include "plotbase.h"

namespace radar::widgets {

class LiveData;

class IfPlot : public PlotBase {
    Q_OBJECT
public:
    explicit IfPlot(LiveData *data, QWidget *parent = nullptr);

    void refresh() override;
    void resetView() override;

    int rampMarkCount() const { return static_cast<int>(m_rampLines.size()); }
    int shadedTransitionCount() const { return static_cast<int>(m_transitions.size()); }

private:
    void rebuildConfiguration();
    void clearItems();

    LiveData *m_data;
    std::uint64_t m_shownRevision = 0;
    std::uint64_t m_shownConfig = 0;
    QVector<QCPGraphData> m_points;
    std::vector<QCPItemStraightLine *> m_rampLines;
    std::vector<QCPItemRect *> m_transitions;
};

} // namespace radar::widgets
