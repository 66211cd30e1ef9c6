#pragma once
// Help > About: the program's version and the versions of what it is built on.

#include <QDialog>

namespace radar::workbench {

class AboutDialog : public QDialog {
    Q_OBJECT
public:
    explicit AboutDialog(const QString &serverIdentity, QWidget *parent = nullptr);
    static QString versionText(const QString &serverIdentity);
};

} // namespace radar::workbench
