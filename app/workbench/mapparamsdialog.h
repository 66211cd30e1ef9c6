#pragma once
// The mapping engine's parameters as the documented JSON object (docs/mapping.md; the thesis'
// values by default), edited as text. OK accepts only what core's paramsFromJson and validate
// accept; otherwise the dialog stays open and says which key is wrong and what is allowed.

#include "mappingparams.h"

#include <QDialog>

class QLabel;
class QPlainTextEdit;

namespace radar::workbench {

class MapParamsDialog : public QDialog {
    Q_OBJECT
public:
    MapParamsDialog(const mapping::MappingParams &params, QWidget *parent = nullptr);
    const mapping::MappingParams &params() const { return m_params; }
    // The text's parameters over the defaults; false and a sentence when unusable.
    static bool parse(const QString &text, mapping::MappingParams &out, QString &error);
    QPlainTextEdit *editor() const { return m_text; }
    void accept() override;

private:
    mapping::MappingParams m_params;
    QPlainTextEdit *m_text = nullptr;
    QLabel *m_error = nullptr;
};

} // namespace radar::workbench
