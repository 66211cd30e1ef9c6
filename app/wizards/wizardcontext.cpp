#include "wizardcontext.h"

#include "beamprocedure.h"
#include "materialsprocedure.h"
#include "rangeprocedure.h"
#include "visibilityprocedure.h"

#include "derivedparams.h"
#include "jsonparse.h"

#include <QFile>
#include <QStandardPaths>

#include <cmath>

namespace radar::wizards {

using namespace characterization;

WizardContext::WizardContext(ProcedureKind k, client::RadarClient *c, bool sim)
    : kind(k), client(c), devices(std::make_unique<client::RadarDevices>(c)), builtInSimulator(sim), useSimulatorScene(sim),
      parameters(k)
{
    instrument = std::make_unique<client::QtInstrument>(devices.get());
    recordingFolder = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/characterization");
}

WizardContext::~WizardContext()
{
    runner.reset(); // before the instrument it drives
    QString ignored;
    recording->close(ignored);
}

QString WizardContext::sceneResource() const
{
    switch (kind) {
    case ProcedureKind::Beam: return QStringLiteral(":/scenes/beam-roof.json");
    case ProcedureKind::Range: return QStringLiteral(":/scenes/range-rail.json");
    case ProcedureKind::Materials: return QStringLiteral(":/scenes/materials-bench.json");
    case ProcedureKind::Visibility: return QStringLiteral(":/scenes/visibility-pane.json");
    }
    return {};
}

QByteArray WizardContext::sceneJson() const
{
    QFile f(sceneResource());
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

std::optional<double> WizardContext::sceneTargetDistance() const
{
    nlohmann::json j;
    std::string error;
    if (!parseJson(sceneJson().toStdString(), j, error) || !j.is_object() || !j.contains("sensor"))
        return std::nullopt;
    try {
        const auto &s = j["sensor"];
        const double sx = s["position"][0], sy = s["position"][1];
        const double h = s.value("heading_deg", 0.0) * M_PI / 180.0;
        if (j.contains("reflectors") && !j["reflectors"].empty()) {
            const auto &p = j["reflectors"][0]["position"];
            return (p[0].get<double>() - sx) * std::cos(h) + (p[1].get<double>() - sy) * std::sin(h);
        }
    } catch (const nlohmann::json::exception &) {
    }
    return std::nullopt;
}

QString WizardContext::sceneMaterial() const
{
    nlohmann::json j;
    std::string error;
    if (!parseJson(sceneJson().toStdString(), j, error) || !j.is_object() || !j.contains("walls") || !j["walls"].is_array() ||
        j["walls"].empty() || !j["walls"][0].is_object())
        return {};
    const auto &w = j["walls"][0];
    return w.contains("material") && w["material"].is_string() ? QString::fromStdString(w["material"].get<std::string>()) : QString();
}

double WizardContext::framePeriodS() const
{
    const double p = derive(config).framePeriodS;
    return p > 0 ? p : 0.05;
}

AnyReport WizardContext::report() const
{
    const Procedure *p = runner ? runner->procedure() : nullptr;
    if (auto *b = dynamic_cast<const BeamProcedure *>(p))
        return b->report();
    if (auto *r = dynamic_cast<const RangeProcedure *>(p))
        return r->report();
    if (auto *m = dynamic_cast<const MaterialsProcedure *>(p))
        return m->report();
    if (auto *v = dynamic_cast<const VisibilityProcedure *>(p))
        return v->report();
    return BeamReport{};
}

QString WizardContext::serverIdentity() const
{
    return client ? client->identity() : QString();
}

} // namespace radar::wizards
