#pragma once
// --benchmark SECONDS: the whole GUI on the built-in simulator running as fast as it can,
// with padding 8 (a 1152-bin profile) and a 2000-row waterfall. Prints the paint rate of each
// plot, the frame ingest rate and the CPU use of the GUI thread and of the whole process.
// With the live map (--map, --drive) the configuration stays the radar's and the figures are
// the map's: frames mapped per second while the feeder runs, the display timer's paints of
// the map view and the plots meanwhile, and the frames lost on the way (seq gaps, unmapped).

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace radar::workbench {

class MainWindow;
class Session;

class Benchmark : public QObject {
    Q_OBJECT
public:
    Benchmark(Session *session, MainWindow *window, double seconds, QObject *parent = nullptr);
    void start();
    int exitCode() const { return m_exitCode; }

    struct Sample {
        double wallS = 0, threadCpuS = 0, processCpuS = 0;
        std::uint64_t frames = 0, profilePaints = 0, waterfallPaints = 0, ifPaints = 0;
        std::uint64_t mapped = 0, mapPaints = 0, displayTicks = 0, idleTicks = 0;
        double mapperCpuS = 0;
    };
    Sample sample() const;

private:
    void poll();
    bool ready();
    void finish();
    QString mapReport(const Sample &end, double seconds) const;

    Session *m_session;
    MainWindow *m_window;
    double m_seconds;
    QTimer m_poll;
    QElapsedTimer m_clock;
    Sample m_start;
    bool m_measuring = false;
    bool m_applied = false;
    int m_exitCode = 0;
};

} // namespace radar::workbench
