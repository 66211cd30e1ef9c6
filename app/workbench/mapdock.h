#pragma once
// The Map dock: the live map view and what drives it - start/stop the simulated drive, pause
// mapping, reset, the algorithm, the engine's parameters (JSON, the thesis' values by default)
// with a re-map of the frames so far and its progress, the pose health and the counts of
// mapped frames and of frames without a usable pose.

#include <QWidget>

#include <functional>

class QCheckBox;
class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;

namespace radar::widgets {
class MapView;
}

namespace radar::workbench {

class MapFeeder;
class Session;

class MapDock : public QWidget {
    Q_OBJECT
public:
    MapDock(Session *session, MapFeeder *feeder, QWidget *parent = nullptr);

    // Called from the main window's display timer: counts, health, progress and the view.
    void refresh();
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
    QLabel *m_health = nullptr;
    QLabel *m_pose = nullptr;
    QLabel *m_counts = nullptr;
};

} // namespace radar::workbench
