#include "procedurekind.h"

#include <QCoreApplication>

namespace radar::wizards {

std::optional<ProcedureKind> procedureKindFromName(const QString &name)
{
    for (ProcedureKind k : {ProcedureKind::Beam, ProcedureKind::Range, ProcedureKind::Materials, ProcedureKind::Visibility})
        if (procedureName(k) == name)
            return k;
    return std::nullopt;
}

QString procedureName(ProcedureKind kind)
{
    switch (kind) {
    case ProcedureKind::Beam: return QStringLiteral("beam");
    case ProcedureKind::Range: return QStringLiteral("range");
    case ProcedureKind::Materials: return QStringLiteral("materials");
    case ProcedureKind::Visibility: return QStringLiteral("visibility");
    }
    return {};
}

QString procedureTitle(ProcedureKind kind)
{
    switch (kind) {
    case ProcedureKind::Beam: return QCoreApplication::translate("radar::wizards::Procedure", "Beam pattern");
    case ProcedureKind::Range: return QCoreApplication::translate("radar::wizards::Procedure", "Range accuracy");
    case ProcedureKind::Materials: return QCoreApplication::translate("radar::wizards::Procedure", "Materials");
    case ProcedureKind::Visibility: return QCoreApplication::translate("radar::wizards::Procedure", "Visibility");
    }
    return {};
}

} // namespace radar::wizards
