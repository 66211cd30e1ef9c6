#pragma once
// The parameter panel's logic without widgets: the configuration being edited, its field
// errors from the core's validate(), the derived physics from derive() and which fields
// differ from the defaults. Field names are the JSON keys of configjson.h.

#include "derivedparams.h"
#include "radarconfig.h"
#include "validation.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <functional>
#include <vector>

namespace radar::widgets {

class ParameterModel : public QObject {
    Q_OBJECT
public:
    explicit ParameterModel(QObject *parent = nullptr);

    const RadarConfig &config() const { return m_config; }
    void setConfig(const RadarConfig &config);
    // Changes part of the configuration; emits changed() once.
    void edit(const std::function<void(RadarConfig &)> &change);

    bool valid() const { return m_errors.empty(); }
    const std::vector<FieldError> &errors() const { return m_errors; }
    QString errorFor(const QString &field) const; // empty when the field is fine
    QString allMessages() const;                   // one line per error

    // Derived physics of the edited configuration; of the last valid one while it is invalid.
    const DerivedParams &derived() const { return m_derived; }

    bool differsFromDefault(const QString &field) const;
    QStringList nonDefaultFields() const;
    static QStringList fieldNames(); // every editable field

    // The configuration the server last reported (applied); pending() tells whether the
    // edited one differs from it.
    void setApplied(const RadarConfig &config);
    bool pending() const { return m_config != m_applied; }
    const RadarConfig &applied() const { return m_applied; }

signals:
    void changed();

private:
    void recompute();

    RadarConfig m_config;
    RadarConfig m_applied;
    std::vector<FieldError> m_errors;
    DerivedParams m_derived;
};

} // namespace radar::widgets
