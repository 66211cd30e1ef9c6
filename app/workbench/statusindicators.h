#pragma once
// The status bar's figures: frames per second, frames dropped (seq gaps) since connect,
// latency from acquisition to paint, config_id and the recording indicator. Rates are
// computed from counter deltas over the update interval.

#include <QElapsedTimer>
#include <QObject>

class QLabel;
class QStatusBar;

namespace radar::workbench {

class StatusIndicators : public QObject {
    Q_OBJECT
public:
    explicit StatusIndicators(QStatusBar *bar);

    // Called on every display tick that painted a new frame acquired at tNs.
    void notePainted(std::uint64_t acquisitionNs);
    // Called a few times a second with the counters.
    void update(std::uint64_t framesIngested, std::uint64_t framesMissed, std::uint64_t paints, quint32 configId,
                bool recording, double recordingS);
    void setSource(const QString &text);

    double framesPerSecond() const { return m_fps; }
    double paintsPerSecond() const { return m_paintFps; }
    double latencyMs() const { return m_latencyMs; }
    QString text() const; // everything, for tests and logs

private:
    QLabel *m_source;
    QLabel *m_fpsLabel;
    QLabel *m_dropped;
    QLabel *m_latency;
    QLabel *m_config;
    QLabel *m_recording;
    QElapsedTimer m_clock;
    std::uint64_t m_lastFrames = 0;
    std::uint64_t m_lastPaints = 0;
    qint64 m_lastMs = 0;
    double m_fps = 0;
    double m_paintFps = 0;
    double m_latencyMs = -1;
};

} // namespace radar::workbench
