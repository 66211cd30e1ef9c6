#pragma once
// Every DDS, ADC, processing and detector setting, with the derived physics beside them
// updating as you type, field-level validation by the core (bad field marked, message shown,
// Apply disabled), non-default values highlighted, presets, and the server's answer to Apply.

#include "parametermodel.h"
#include "presetstore.h"

#include <QHash>
#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;

namespace radar::widgets {

class ParameterPanel : public QWidget {
    Q_OBJECT
public:
    explicit ParameterPanel(QWidget *parent = nullptr);

    ParameterModel *model() { return &m_model; }
    void setPresetStore(const PresetStore &store);

    // The configuration the server reports; loaded into the fields unless the user has edits
    // that were not applied yet.
    void setServerConfig(const RadarConfig &config, quint32 configId);
    // The server's answer to the last Apply, in words.
    void setServerAnswer(bool ok, const QString &message);
    void setConnected(bool connected);

    bool applyEnabled() const;
    QString serverAnswer() const;
    QString errorText() const;
    QWidget *fieldWidget(const QString &field) const { return m_fields.value(field); }
    QString derivedText(const QString &key) const; // "bin_m", "range_min_m", ...

signals:
    void applyRequested(const RadarConfig &config);

private:
    QWidget *buildDds();
    QWidget *buildAdcAndProcessing();
    QWidget *buildDetector();
    QWidget *buildDerived();
    QWidget *buildPresets();
    QSpinBox *intField(const QString &field, int lo, int hi, void (*set)(RadarConfig &, int));
    QComboBox *enumField(const QString &field, const QStringList &items, void (*set)(RadarConfig &, int));
    void addDerived(QFormLayout *form, const QString &key, const QString &label);
    void loadFields();
    void modelChanged();
    void markFields();
    void updateDerived();
    void applyPreset(int index);
    void savePreset();
    void importPreset();
    void exportPreset();
    void reloadPresets();

    ParameterModel m_model;
    PresetStore m_store;
    std::vector<Preset> m_presets;
    QHash<QString, QWidget *> m_fields;
    QHash<QString, QLabel *> m_derived;
    QHash<QString, QString> m_parseErrors; // text fields that do not hold a number
    QDoubleSpinBox *m_bandwidth = nullptr;
    QDoubleSpinBox *m_threshold = nullptr;
    QLineEdit *m_pfa = nullptr;
    QCheckBox *m_bandOnly = nullptr;
    QComboBox *m_presetBox = nullptr;
    QLabel *m_errors = nullptr;
    QLabel *m_answer = nullptr;
    QLabel *m_configId = nullptr;
    QPushButton *m_apply = nullptr;
    QPushButton *m_revert = nullptr;
    bool m_connected = false;
    bool m_loading = false;
};

} // namespace radar::widgets
