#pragma once
// The Map dock: the live map view and what drives it - start/stop the simulated drive, pause
// mapping, reset, the algorithm, the engine's parameters (JSON, the thesis' values by default)
// with a re-map of the frames so far and its progress, the pose health and the counts of
// mapped frames and of frames without a usable pose.

#include "posehealth.h"

#include <QElapsedTimer>
#include <QWidget>

#include <functional>

class QCheckBox;
class QComboBox;
class QProgressBar;
class QPushButton;

namespace radar::widgets {
class MapView;
class SteadyLabel;
}

namespace radar::workbench {

class MapFeeder;
class Session;

class MapDock : public QWidget {
    Q_OBJECT
public:
    MapDock(Session *session, MapFeeder *feeder, QWidget *parent = nullptr);

    // Called from the main window's display timer: the view and progress every call, the counts,
    // health and pose texts every kTextIntervalMs (or at once when the pose health changes).
    void refresh();
    static constexpr int kTextIntervalMs = 200;
    void resetView();
    widgets::MapView *view() const { return m_view; }
    QString healthText() const;
    QString countsText() const;
    bool driveButtonsEnabled() const;

private:
    void buildControls();
    void chooseAlgorithm(int index);
    void editParameters();
    void mapperChanged();
    void updateRobot();
    void updateTexts(PoseHealth::State state);
    void updateDriveButtons();

    Session *m_session;
    MapFeeder *m_feeder;
    widgets::MapView *m_view = nullptr;
    QPushButton *m_startDrive = nullptr;
    QPushButton *m_stopDrive = nullptr;
    QCheckBox *m_pause = nullptr;
    QPushButton *m_reset = nullptr;
    QComboBox *m_algorithm = nullptr;
    QPushButton *m_params = nullptr;
    QPushButton *m_remap = nullptr;
    QProgressBar *m_progress = nullptr;
    widgets::SteadyLabel *m_health = nullptr;
    widgets::SteadyLabel *m_pose = nullptr;
    widgets::SteadyLabel *m_counts = nullptr;
    QElapsedTimer m_textClock;
    PoseHealth::State m_shownState = PoseHealth::State::Unknown;
};

} // namespace radar::workbench
