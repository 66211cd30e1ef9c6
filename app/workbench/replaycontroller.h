#pragma once
// Replays a recording into the live data as if it came from the radar: the core's ReplaySource
// makes each frame due at its recorded time (scaled by the speed), a timer hands the due frames
// to the FrameSink, and each new config_id's configuration is parsed from the recording first.

#include "framesink.h"

#include <QObject>
#include <QString>
#include <QTimer>

#include <memory>
#include <set>

namespace radar::recording {
class ReplaySource;
}

namespace radar::workbench {

class ReplayController : public QObject {
    Q_OBJECT
public:
    explicit ReplayController(widgets::FrameSink *sink, QObject *parent = nullptr);
    ~ReplayController() override;

    bool open(const QString &path, QString &error);
    bool isOpen() const { return static_cast<bool>(m_source); }
    QString path() const { return m_path; }
    QString serverIdentity() const; // the recording server's *IDN? answer, as recorded
    QString recordedSource() const; // where its frames came from, as recorded

    void setPlaying(bool play);
    void setSpeed(double factor); // 0: as fast as possible
    void setLoop(bool loop);
    void seek(double fraction); // 0 = first frame, 1 = last
    double position() const;    // fraction played
    quint64 frameCount() const;
    QString positionText() const;

signals:
    void progressed(double fraction, const QString &text);
    void failed(const QString &message);

private:
    void pump();
    bool announceConfig(std::uint32_t configId);

    widgets::FrameSink *m_sink;
    std::unique_ptr<recording::ReplaySource> m_source;
    QTimer m_timer;
    QString m_path;
    std::set<std::uint32_t> m_announced;
    int m_ticks = 0;
};

} // namespace radar::workbench
