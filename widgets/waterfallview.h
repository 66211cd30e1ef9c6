#pragma once
// The waterfall with its controls: colour map, dB range (own or the profile's), history
// length and pause.

#include "profileplot.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace radar::widgets {

class WaterfallWidget;

class WaterfallView : public QWidget {
    Q_OBJECT
public:
    explicit WaterfallView(LiveData *data, QWidget *parent = nullptr);

    WaterfallWidget *waterfall() const { return m_widget; }
    void setProfileDisplay(const ProfileDisplay &display); // used while the range is shared
    void setHistory(int rows);
    void setColorMap(int index);
    void setPaused(bool paused);
    bool paused() const;
    int history() const;
    int colorMapIndex() const;

private:
    void levelsChanged();

    LiveData *m_data;
    WaterfallWidget *m_widget;
    QComboBox *m_colorMap;
    QCheckBox *m_shared;
    QDoubleSpinBox *m_low;
    QDoubleSpinBox *m_high;
    QSpinBox *m_history;
    QPushButton *m_pause;
    QLabel *m_readout;
    ProfileDisplay m_profile;
};

} // namespace radar::widgets
