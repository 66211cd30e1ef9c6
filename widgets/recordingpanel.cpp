#include "recordingpanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>

namespace radar::widgets {

RecordingPanel::RecordingPanel(QWidget *parent)
    : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(buildRecord());
    layout->addWidget(buildReplay());
    layout->addWidget(buildNote());
    m_message = new QLabel(this);
    m_message->setWordWrap(true);
    layout->addWidget(m_message);
    layout->addStretch(1);
    setRecording(false, 0, 0);
}

QStringList RecordingPanel::speedNames()
{
    return {QStringLiteral("0.25x"), QStringLiteral("0.5x"), QStringLiteral("1x"), QStringLiteral("2x"),
            QStringLiteral("4x"), QStringLiteral("8x")};
}

double RecordingPanel::speedOfIndex(int index)
{
    static const double speeds[] = {0.25, 0.5, 1.0, 2.0, 4.0, 8.0};
    return speeds[std::clamp(index, 0, 5)];
}

QWidget *RecordingPanel::buildRecord()
{
    auto *group = new QGroupBox(tr("Record"), this);
    auto *form = new QFormLayout(group);
    m_file = new QLineEdit(group);
    m_file->setText(QDir::home().filePath(
        QStringLiteral("radar-%1.sqlite").arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss")))));
    auto *browse = new QPushButton(tr("..."), group);
    browse->setToolTip(tr("Choose the recording file"));
    auto *fileRow = new QHBoxLayout;
    fileRow->addWidget(m_file, 1);
    fileRow->addWidget(browse);
    form->addRow(tr("File"), fileRow);
    m_record = new QPushButton(tr("Record"), group);
    m_record->setToolTip(tr("Start or stop recording the frames (Ctrl+R)"));
    m_record->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    m_status = new QLabel(group);
    form->addRow(m_record, m_status);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Record to"), m_file->text(), tr("Recordings (*.sqlite)"));
        if (!path.isEmpty())
            m_file->setText(path);
    });
    connect(m_record, &QPushButton::clicked, this, [this] {
        if (m_recording) {
            emit stopRequested();
            return;
        }
        if (m_file->text().trimmed().isEmpty()) {
            setMessage(tr("Enter a file name for the recording first"), false);
            return;
        }
        emit recordRequested(m_file->text().trimmed());
    });
    return group;
}

QWidget *RecordingPanel::buildReplay()
{
    auto *group = new QGroupBox(tr("Replay"), this);
    auto *layout = new QVBoxLayout(group);
    auto *row = new QHBoxLayout;
    m_open = new QPushButton(tr("Open..."), group);
    m_play = new QPushButton(tr("Play"), group);
    m_play->setCheckable(true);
    m_speed = new QComboBox(group);
    m_speed->addItems(speedNames());
    m_speed->setCurrentIndex(2);
    m_speed->setToolTip(tr("Replay speed"));
    m_loop = new QCheckBox(tr("Loop"), group);
    row->addWidget(m_open);
    row->addWidget(m_play);
    row->addWidget(m_speed);
    row->addWidget(m_loop);
    layout->addLayout(row);
    m_timeline = new QSlider(Qt::Horizontal, group);
    m_timeline->setRange(0, 1000);
    m_timeline->setToolTip(tr("Drag to seek"));
    m_position = new QLabel(group);
    layout->addWidget(m_timeline);
    layout->addWidget(m_position);
    connect(m_open, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open recording"), QDir::homePath(), tr("Recordings (*.sqlite);;All files (*)"));
        if (!path.isEmpty())
            emit openReplayRequested(path);
    });
    connect(m_play, &QPushButton::toggled, this, [this](bool on) {
        m_play->setText(on ? tr("Pause") : tr("Play"));
        emit playRequested(on);
    });
    connect(m_speed, &QComboBox::currentIndexChanged, this, [this](int i) { emit speedChanged(speedOfIndex(i)); });
    connect(m_loop, &QCheckBox::toggled, this, &RecordingPanel::loopChanged);
    connect(m_timeline, &QSlider::sliderMoved, this, [this](int v) { emit seekRequested(v / 1000.0); });
    return group;
}

QWidget *RecordingPanel::buildNote()
{
    auto *group = new QGroupBox(tr("Note"), this);
    auto *row = new QHBoxLayout(group);
    m_note = new QLineEdit(group);
    m_note->setPlaceholderText(tr("e.g. corner reflector moved to 4 m"));
    m_addNote = new QPushButton(tr("Add"), group);
    m_addNote->setToolTip(tr("Adds the note to the recording at the current time"));
    row->addWidget(m_note, 1);
    row->addWidget(m_addNote);
    auto add = [this] {
        const QString text = m_note->text().trimmed();
        if (text.isEmpty()) {
            setMessage(tr("The note is empty; type the annotation first"), false);
            return;
        }
        emit noteAdded(text);
        m_note->clear();
    };
    connect(m_addNote, &QPushButton::clicked, this, add);
    connect(m_note, &QLineEdit::returnPressed, this, add);
    return group;
}

void RecordingPanel::setRecording(bool active, double seconds, quint64 frames)
{
    m_recording = active;
    m_record->setText(active ? tr("Stop") : tr("Record"));
    m_status->setText(active ? tr("recording %1 s, %2 frames").arg(seconds, 0, 'f', 1).arg(frames)
                             : (frames > 0 ? tr("stopped after %1 s, %2 frames").arg(seconds, 0, 'f', 1).arg(frames) : tr("idle")));
    m_file->setEnabled(!active);
}

void RecordingPanel::setRecordAvailable(bool available, const QString &why)
{
    m_record->setEnabled(available);
    m_addNote->setEnabled(available);
    if (!available && !why.isEmpty())
        m_status->setText(why);
}

void RecordingPanel::setReplayAvailable(bool available, const QString &why)
{
    for (QWidget *w : std::initializer_list<QWidget *>{m_play, m_speed, m_loop, m_timeline})
        w->setEnabled(available);
    if (!why.isEmpty())
        m_position->setText(why);
}

void RecordingPanel::setPlaying(bool playing)
{
    const QSignalBlocker block(m_play);
    m_play->setChecked(playing);
    m_play->setText(playing ? tr("Pause") : tr("Play"));
}

void RecordingPanel::setReplayPosition(double fraction, const QString &text)
{
    if (!m_timeline->isSliderDown())
        m_timeline->setValue(static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * 1000)));
    m_position->setText(text);
}

void RecordingPanel::setMessage(const QString &text, bool ok)
{
    m_message->setText(text);
    m_message->setStyleSheet(ok ? QString() : QStringLiteral("color: #b00000;"));
}

QString RecordingPanel::fileName() const { return m_file->text(); }
void RecordingPanel::setFileName(const QString &path) { m_file->setText(path); }

} // namespace radar::widgets
