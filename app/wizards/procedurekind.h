#pragma once
// The four characterization procedures as the wizards name them (cli.md's names).

#include <QString>

#include <optional>

namespace radar::wizards {

enum class ProcedureKind { Beam, Range, Materials, Visibility };

// "beam", "range", "materials", "visibility"; nullopt for anything else.
std::optional<ProcedureKind> procedureKindFromName(const QString &name);
QString procedureName(ProcedureKind kind);
// The translated title: "Beam pattern", "Range accuracy", ...
QString procedureTitle(ProcedureKind kind);

} // namespace radar::wizards
