#include "reportsummary.h"

#include <QCoreApplication>

#include <cmath>

namespace radar::wizards {

using namespace characterization;

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("radar::wizards", text);
}

QString num(double v, int decimals, const QString &unit)
{
    if (!std::isfinite(v))
        return tr("not determined");
    return QStringLiteral("%1 %2").arg(v, 0, 'f', decimals).arg(unit);
}

// Angles through tr(): "deg" in English, the degree sign where a language writes it (Czech).
QString degrees(double v)
{
    if (!std::isfinite(v))
        return tr("not determined");
    return tr("%1 deg").arg(v, 0, 'f', 1);
}

void crossSection(SummaryRows &rows, const std::optional<CrossSection> &cs, const QString &name)
{
    if (!cs || cs->anglesDeg.size() < 2) {
        rows.push_back({name, tr("not scanned")});
        return;
    }
    rows.push_back({name + tr(": half-power width"), degrees(cs->widthDeg)});
    rows.push_back({name + tr(": peak at"), degrees(cs->peakDeg)});
    if (cs->fit.ok)
        rows.push_back({name + tr(": Gaussian fit width"),
                        tr("%1 ± %2 deg").arg(cs->fit.widthDeg, 0, 'f', 1).arg(cs->fit.widthStdDeg, 0, 'f', 1)});
    QStringList lobes;
    for (const Sidelobe &s : cs->sidelobes)
        lobes << tr("%1 deg: %2 dB").arg(s.angleDeg, 0, 'f', 1).arg(s.levelDb, 0, 'f', 1);
    rows.push_back({name + tr(": sidelobes"), lobes.isEmpty() ? tr("none") : lobes.join(QStringLiteral("; "))});
}

void stats(SummaryRows &rows, const ErrorStats &e, const QString &name)
{
    rows.push_back({name, tr("mean %1 cm, std %2 cm, RMS %3 cm over %4 frames")
                              .arg(e.meanM * 100, 0, 'f', 2)
                              .arg(e.stdM * 100, 0, 'f', 2)
                              .arg(e.rmsM * 100, 0, 'f', 2)
                              .arg(e.n)});
}

void addRows(SummaryRows &rows, const BeamReport &r)
{
    {
        rows.push_back({tr("Reflector range"), num(r.reflectorM, 2, QStringLiteral("m"))});
        rows.push_back({tr("Nodes measured"), QString::number(r.nodes.size())});
        crossSection(rows, r.horizontal, tr("Horizontal"));
        crossSection(rows, r.vertical, tr("Vertical"));
    }
}

void addRows(SummaryRows &rows, const RangeReport &r)
{
    {
        rows.push_back({tr("Steps measured"), QString::number(r.steps.size())});
        rows.push_back({tr("Valid band from"), num(r.minValidM, 2, QStringLiteral("m"))});
        stats(rows, r.error, tr("Error, maximum bin (thesis)"));
        stats(rows, r.refinedError, tr("Error, refined"));
        if (r.fit.ok)
            rows.push_back({tr("Calibration fit (refined)"), tr("measured = %1 × true %2 %3 m (±%4, ±%5 m)")
                                                                 .arg(r.fit.scale, 0, 'f', 5)
                                                                 .arg(r.fit.offsetM < 0 ? QStringLiteral("−") : QStringLiteral("+"))
                                                                 .arg(std::abs(r.fit.offsetM), 0, 'f', 4)
                                                                 .arg(r.fit.scaleStd, 0, 'f', 5)
                                                                 .arg(r.fit.offsetStdM, 0, 'f', 4)});
    }
}

void addRows(SummaryRows &rows, const MaterialsReport &r)
{
    {
        rows.push_back({tr("Reference (air)"), num(r.referenceDb, 1, QStringLiteral("dBFS"))});
        rows.push_back({tr("Sample / reflector at"), QStringLiteral("%1 m / %2 m").arg(r.sampleM, 0, 'f', 2).arg(r.reflectorM, 0, 'f', 2)});
        rows.push_back({tr("Samples measured"), QString::number(r.samples.size())});
    }
}

void addRows(SummaryRows &rows, const VisibilityReport &r)
{
    {
        rows.push_back({tr("Material"), QString::fromStdString(r.material)});
        rows.push_back({tr("Distance to the spot"), num(r.distanceM, 2, QStringLiteral("m"))});
        rows.push_back({tr("Angles measured"), QString::number(r.angles.size())});
        rows.push_back({tr("Visibility angle (-3 dB, full)"), degrees(r.visibilityDeg)});
        rows.push_back({tr("Diffuse floor"), num(r.diffuseDb, 1, QStringLiteral("dB"))});
    }
}
} // namespace

SummaryRows summaryRows(const AnyReport &report)
{
    SummaryRows rows;
    std::visit([&rows](const auto &r) { addRows(rows, r); }, report);
    return rows;
}

SampleTable sampleTable(const AnyReport &report)
{
    SampleTable t;
    const auto *m = std::get_if<MaterialsReport>(&report);
    if (!m)
        return t;
    t.header = QStringList{tr("Material"), tr("Transmittance"), tr("Reflectivity")};
    for (const MaterialResult &s : m->samples)
        t.rows.push_back({QString::fromStdString(s.name), num(s.transmittanceDb, 1, QStringLiteral("dB")),
                          num(s.reflectivityDb, 1, QStringLiteral("dB"))});
    return t;
}

} // namespace radar::wizards
