#pragma once
// The range profile plot with its controls: dB/linear, averaging time constant, peak hold
// decay, min hold, reference level and dynamic range.

#include "profileplot.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace radar::widgets {

class ProfileView : public QWidget {
    Q_OBJECT
public:
    explicit ProfileView(LiveData *data, QWidget *parent = nullptr);

    ProfilePlot *plot() const { return m_plot; }
    ProfileDisplay display() const { return m_plot->display(); }
    void setDisplay(const ProfileDisplay &display); // updates the controls too

signals:
    void displayChanged(const ProfileDisplay &display);

private:
    void controlsChanged();

    LiveData *m_data;
    ProfilePlot *m_plot;
    QComboBox *m_scale;
    QCheckBox *m_average;
    QDoubleSpinBox *m_tau;
    QCheckBox *m_peak;
    QDoubleSpinBox *m_decay;
    QCheckBox *m_min;
    QDoubleSpinBox *m_reference;
    QDoubleSpinBox *m_dynamicRange;
    QLabel *m_readout;
};

} // namespace radar::widgets
