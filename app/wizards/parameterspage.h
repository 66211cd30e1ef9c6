#pragma once
// The parameters page: the procedure's fields with their defaults, the check of what is typed
// (one sentence naming the field at fault) and how long the run will take.

#include <QWizardPage>

#include <vector>

class QLabel;
class QLineEdit;

namespace radar::wizards {

class WizardContext;

class ParametersPage : public QWizardPage {
    Q_OBJECT
public:
    ParametersPage(WizardContext *context, QWidget *parent = nullptr);
    void initializePage() override;
    bool isComplete() const override;
    QLineEdit *field(const QString &key) const;
    QString message() const;
    QString estimate() const;

private:
    void edited();

    WizardContext *m_context;
    std::vector<QLineEdit *> m_edits;
    QLabel *m_message;
    QLabel *m_estimate;
    QLabel *m_note;
};

} // namespace radar::wizards
