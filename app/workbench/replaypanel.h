#pragma once
// Shown in the Connection dock while a recording plays: which file, the server that recorded it
// (its *IDN?) and where the replay is, instead of an empty address and a Connect button.

#include <QWidget>

class QLabel;

namespace radar::workbench {

class ReplayController;

class ReplayPanel : public QWidget {
    Q_OBJECT
public:
    explicit ReplayPanel(ReplayController *replay, QWidget *parent = nullptr);
    void refresh(); // file and identity when a recording is opened, position as it plays
    QString text() const;

private:
    ReplayController *m_replay;
    QLabel *m_file = nullptr;
    QLabel *m_server = nullptr;
    QLabel *m_source = nullptr;
    QLabel *m_position = nullptr;
};

} // namespace radar::workbench
