#pragma once
// The check page: connected, lock held, devices present, target found, each with its reason
// (CheckModel). Entering the page (or "Check again") asks the server: the lock, the devices,
// on the built-in simulator the procedure's scene, the configuration, and a few frames for the
// target.

#include "checkmodel.h"

#include <functional>

#include <QPointer>
#include <QString>
#include <QWizardPage>

class QPushButton;
class QTreeWidget;

namespace radar::client {
class DeviceCall;
}

namespace radar::wizards {

class WizardContext;

class CheckPage : public QWizardPage {
    Q_OBJECT
public:
    CheckPage(WizardContext *context, QWidget *parent = nullptr);
    void initializePage() override;
    bool isComplete() const override;
    const std::vector<CheckItem> &items() const { return m_items; }
    bool checking() const { return m_checking; }
    void runChecks();

signals:
    void checksFinished(bool passed);

private:
    void askLock();
    void askDevices();
    void loadScene();
    void askConfig();
    void measureTarget();
    void finish();
    void show();
    // Keeps the one call in flight; a new check drops the old one's answer.
    client::DeviceCall *track(client::DeviceCall *call);
    // Tracks `call`; when it fails its error goes to the check's `reason` field and the checks
    // end, otherwise `next` runs with it.
    void onSuccess(client::DeviceCall *call, QString CheckInputs::*reason, std::function<void(client::DeviceCall *)> next);

    WizardContext *m_context;
    QTreeWidget *m_list;
    QPushButton *m_again;
    std::vector<CheckItem> m_items;
    QPointer<client::DeviceCall> m_call;
    bool m_checking = false;
    int m_generation = 0;
};

} // namespace radar::wizards
