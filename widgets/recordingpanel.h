#pragma once
// Recording dock: record with a file name, duration and frame count; replay with play/pause,
// speed, loop and a timeline slider; a note field that adds an annotation to the recording.
// Only signals and displays: the wiring decides what backs them.

#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSlider;

namespace radar::widgets {

class RecordingPanel : public QWidget {
    Q_OBJECT
public:
    explicit RecordingPanel(QWidget *parent = nullptr);

    void setRecording(bool active, double seconds, quint64 frames);
    void setRecordAvailable(bool available, const QString &why = {});
    // Play, speed, loop and timeline; Open stays available.
    void setReplayAvailable(bool available, const QString &why = {});
    void setPlaying(bool playing);
    void setReplayPosition(double fraction, const QString &text);
    void setMessage(const QString &text, bool ok);
    QString fileName() const;
    void setFileName(const QString &path);
    bool isRecording() const { return m_recording; }

    static QStringList speedNames();
    static double speedOfIndex(int index);

signals:
    void recordRequested(const QString &path);
    void stopRequested();
    void openReplayRequested(const QString &path);
    void playRequested(bool play);
    void speedChanged(double factor);
    void loopChanged(bool loop);
    void seekRequested(double fraction);
    void noteAdded(const QString &text);

private:
    QWidget *buildRecord();
    QWidget *buildReplay();
    QWidget *buildNote();

    QLineEdit *m_file = nullptr;
    QPushButton *m_record = nullptr;
    QLabel *m_status = nullptr;
    QPushButton *m_open = nullptr;
    QPushButton *m_play = nullptr;
    QComboBox *m_speed = nullptr;
    QCheckBox *m_loop = nullptr;
    QSlider *m_timeline = nullptr;
    QLabel *m_position = nullptr;
    QLineEdit *m_note = nullptr;
    QPushButton *m_addNote = nullptr;
    QLabel *m_message = nullptr;
    bool m_recording = false;
};

} // namespace radar::widgets
