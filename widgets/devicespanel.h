#pragma once
// Devices dock: pose readout from the frames, pan-tilt jog and go-to, the sweeper
// (on/off, amplitude, period, angle) and the linear stage. It only produces SCPI commands;
// the wiring sends them and reports failures back with showResult().

#include "frame.h"

#include <QWidget>

class QDoubleSpinBox;
class QLabel;

namespace radar::widgets {

class DevicesPanel : public QWidget {
    Q_OBJECT
public:
    explicit DevicesPanel(QWidget *parent = nullptr);

    void showFrame(const Frame &frame); // pose, pan, tilt, sweeper of the newest frame
    void showResult(const QString &text, bool ok);
    QString poseText() const;

    // The commands, exposed for tests and shortcuts.
    static QString panTiltCommand(double panDeg, double tiltDeg);
    static QString sweeperScanCommand(double amplitudeDeg, double periodS);

signals:
    void commandRequested(const QString &scpi);

private:
    QWidget *buildPanTilt();
    QWidget *buildSweeper();
    QWidget *buildStage();
    void jog(double dPan, double dTilt);

    QLabel *m_pose;
    QLabel *m_result;
    QDoubleSpinBox *m_pan;
    QDoubleSpinBox *m_tilt;
    QDoubleSpinBox *m_step;
    QDoubleSpinBox *m_amplitude;
    QDoubleSpinBox *m_period;
    QDoubleSpinBox *m_angle;
    QDoubleSpinBox *m_stage;
    double m_lastPan = 0, m_lastTilt = 0;
};

} // namespace radar::widgets
