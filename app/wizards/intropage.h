#pragma once
// The wizard's first page: what the procedure measures, what you need and how to set it up,
// with a drawing; on the built-in simulator, whether it loads the procedure's scene and does
// the hand steps itself.

#include <QWizardPage>

class QCheckBox;

namespace radar::wizards {

class WizardContext;

class IntroPage : public QWizardPage {
    Q_OBJECT
public:
    IntroPage(WizardContext *context, QWidget *parent = nullptr);
    bool validatePage() override;

private:
    WizardContext *m_context;
    QCheckBox *m_useScene = nullptr;
};

} // namespace radar::wizards
