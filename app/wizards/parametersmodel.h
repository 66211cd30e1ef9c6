#pragma once
// The parameters page's logic: the procedure's fields as text (named like radar-characterize's
// options, with cli.md's defaults), their check with one sentence naming the field at fault,
// the run's duration from Procedure::estimatedSeconds, and the procedure built from them.

#include "procedurekind.h"

#include "procedure.h"
#include "procedureparams.h"

#include <QCoreApplication>
#include <QString>
#include <QStringList>

#include <memory>
#include <variant>
#include <vector>

namespace radar::wizards {

using AnyParams = std::variant<characterization::BeamParams, characterization::RangeParams, characterization::MaterialsParams,
                               characterization::VisibilityParams>;

class ParametersModel {
    Q_DECLARE_TR_FUNCTIONS(radar::wizards::ParametersModel)
public:
    struct Field {
        QString key;    // the CLI option without "--": "pan", "per-node", ...
        QString label;  // translated
        QString value;
        QString hint;   // translated: what may go in
    };

    explicit ParametersModel(ProcedureKind kind);

    ProcedureKind kind() const { return m_kind; }
    const std::vector<Field> &fields() const { return m_fields; }
    QString value(const QString &key) const;
    // False when there is no such field.
    bool setValue(const QString &key, const QString &value);
    // "--pan -30:30:3 --tilt 0": fields by their option names; false with `error` naming the
    // option that is not one of this procedure's.
    bool applyArguments(const QString &arguments, QString &error);

    // Empty when the parameters are fine; else one sentence naming the field and what is allowed.
    QString validate() const;
    // Valid only when validate() is empty.
    AnyParams params() const;
    std::unique_ptr<characterization::Procedure> makeProcedure(characterization::Instrument &instrument) const;
    int stepCount() const;                           // 0 when invalid
    double estimatedSeconds(double framePeriodS) const; // NaN when invalid
    // "1 h 05 min", "3 min 20 s", "45 s".
    static QString formatDuration(double seconds);

private:
    void add(const QString &key, const QString &label, const QString &value, const QString &hint);
    QString parse(AnyParams &out) const;
    QString labelled(const std::string &coreMessage) const;
    QString labelFor(const QString &key) const;

    ProcedureKind m_kind;
    std::vector<Field> m_fields;
};

} // namespace radar::wizards
