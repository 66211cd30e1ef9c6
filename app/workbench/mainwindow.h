#pragma once
// The workbench's main window: range profile and waterfall in the middle, docks for the
// connection, parameters, IF signal, devices and recording, a status bar, and a display timer
// that repaints the plots at up to ~60 fps from the newest data.

#include "registeredview.h"

#include <QMainWindow>
#include <QTimer>

#include <vector>

class QLabel;
class QMenu;
class QStackedWidget;

namespace radar::widgets {
class ConnectionPanel;
class DevicesPanel;
class IfPlot;
class ParameterPanel;
class ProfileView;
class RecordingPanel;
class WaterfallView;
} // namespace radar::widgets

namespace radar::workbench {

class MapDock;
class MapFeeder;
class ReplayPanel;
class Session;
class StatusIndicators;
class TokenPrompt;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(Session *session, QWidget *parent = nullptr);
    ~MainWindow() override;

    widgets::ParameterPanel *parameters() const { return m_parameters; }
    widgets::ProfileView *profile() const { return m_profile; }
    widgets::WaterfallView *waterfallView() const { return m_waterfall; }
    widgets::IfPlot *ifPlot() const { return m_ifPlot; }
    StatusIndicators *status() const { return m_status; }
    TokenPrompt *tokenPrompt() const { return m_tokenPrompt; }
    QString bannerText() const;

    // Repaints per second of each plot are counted; the sum is the "paint" count.
    std::uint64_t paintCount() const;
    std::uint64_t profilePaints() const;
    std::uint64_t waterfallPaints() const;
    std::uint64_t ifPaints() const;
    // Ticks of the ~60 Hz display timer so far (each refreshes every registered view).
    std::uint64_t displayTicks() const { return m_displayTicks; }
    // Ticks that found no frame newer than the last tick's (the plots had nothing to repaint).
    std::uint64_t ticksWithoutNewFrames() const { return m_ticksWithoutNewFrames; }

    void restoreLayout();

    // Views the window refreshes, resets and keeps the settings of, in registration order.
    void registerView(RegisteredView view);
    const std::vector<RegisteredView> &views() const { return m_views; }
    // The Map dock for the live map fed by `feeder` (--map, --drive).
    void showMap(MapFeeder *feeder);
    MapDock *mapDock() const { return m_mapDock; }
    ReplayPanel *replayPanel() const { return m_replayPanel; }
    bool showsReplay() const;
    // The size and place within a screen's available area (fitToScreen() uses the window's
    // screen); the docks share the width in proportion.
    void fitTo(const QRect &available);

protected:
    void closeEvent(QCloseEvent *event) override;

private:
    void buildCentral();
    void buildDocks();
    void buildMenus();
    void buildLanguageMenu(QMenu *menu);
    void registerPlotViews();
    void fitToScreen();
    void arrangeDocks(const QSize &size);
    void showReplaySource();
    void wireSession();
    void wireRecording();
    void displayTick();
    void statusTick();
    void connectionChanged();
    void saveSettings();
    void loadViewSettings();
    void showAbout();
    void showGuide();
    QDockWidget *addDock(const QString &title, const QString &name, QWidget *content, Qt::DockWidgetArea area);

    Session *m_session;
    QLabel *m_banner = nullptr;
    widgets::ProfileView *m_profile = nullptr;
    widgets::WaterfallView *m_waterfall = nullptr;
    widgets::IfPlot *m_ifPlot = nullptr;
    widgets::ParameterPanel *m_parameters = nullptr;
    widgets::ConnectionPanel *m_connectionPanel = nullptr;
    widgets::DevicesPanel *m_devices = nullptr;
    widgets::RecordingPanel *m_recordingPanel = nullptr;
    QStackedWidget *m_connectionStack = nullptr;
    ReplayPanel *m_replayPanel = nullptr;
    MapDock *m_mapDock = nullptr;
    std::vector<RegisteredView> m_views;
    StatusIndicators *m_status = nullptr;
    TokenPrompt *m_tokenPrompt = nullptr;
    QMenu *m_viewMenu = nullptr;
    QTimer m_display;
    QTimer m_statusTimer;
    std::uint64_t m_paintedRevision = 0;
    std::uint64_t m_displayTicks = 0;
    std::uint64_t m_ticksWithoutNewFrames = 0;
};

} // namespace radar::workbench
