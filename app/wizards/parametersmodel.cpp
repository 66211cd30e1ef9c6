#include "parametersmodel.h"

#include "beamprocedure.h"
#include "materialsprocedure.h"
#include "rangeprocedure.h"
#include "visibilityprocedure.h"

#include "numbertext.h"

#include <QRegularExpression>

#include <algorithm>
#include <cmath>
#include <limits>

namespace radar::wizards {

using namespace characterization;

namespace {

QString text(double v)
{
    return QString::fromStdString(shortestText(v));
}

QString sweepText(const Sweep &s)
{
    return s.from == s.to ? text(s.from) : text(s.from) + QLatin1Char(':') + text(s.to) + QLatin1Char(':') + text(s.step);
}

// A decimal comma is taken as well: a Czech user types one.
bool number(const QString &s, double &out)
{
    QString t = s.trimmed();
    t.replace(QLatin1Char(','), QLatin1Char('.'));
    return !t.isEmpty() && parseNumber(t.toStdString(), out) && std::isfinite(out);
}

bool count(const QString &s, int &out)
{
    bool ok = false;
    out = s.trimmed().toInt(&ok);
    return ok;
}

} // namespace

ParametersModel::ParametersModel(ProcedureKind kind) : m_kind(kind)
{
    const QString sweepHint = tr("FROM:TO:STEP or one value");
    const QString countHint = tr("1 to 10000 frames");
    switch (kind) {
    case ProcedureKind::Beam: {
        const BeamParams d;
        add(QStringLiteral("pan"), tr("Pan angles (deg)"), sweepText(d.pan), sweepHint);
        add(QStringLiteral("tilt"), tr("Tilt angles (deg)"), sweepText(d.tilt), sweepHint);
        add(QStringLiteral("per-node"), tr("Frames per node"), QString::number(d.perNode), countHint);
        break;
    }
    case ProcedureKind::Range: {
        const RangeParams d;
        add(QStringLiteral("target-distance"), tr("Target distance (m)"), QString(), tr("measured from the sensor's start along boresight"));
        add(QStringLiteral("from"), tr("True range from (m)"), text(d.trueRange.from), tr("metres"));
        add(QStringLiteral("to"), tr("True range to (m)"), text(d.trueRange.to), tr("metres"));
        add(QStringLiteral("step"), tr("Step (m)"), text(d.trueRange.step), tr("metres"));
        add(QStringLiteral("per-step"), tr("Frames per step"), QString::number(d.perStep), countHint);
        add(QStringLiteral("detector"), tr("Detector"), QStringLiteral("max"), tr("max, threshold or cfar"));
        break;
    }
    case ProcedureKind::Materials: {
        const MaterialsParams d;
        QStringList names;
        for (const std::string &n : builtinSamples())
            names << QString::fromStdString(n);
        add(QStringLiteral("samples"), tr("Samples"), names.join(QLatin1Char(',')), tr("names separated by commas"));
        add(QStringLiteral("per-sample"), tr("Frames per sample"), QString::number(d.perSample), countHint);
        break;
    }
    case ProcedureKind::Visibility: {
        const VisibilityParams d;
        add(QStringLiteral("material"), tr("Surface material"), QStringLiteral("brick"), tr("for the report"));
        add(QStringLiteral("angles"), tr("Angles (deg)"), sweepText(d.angles), sweepHint);
        add(QStringLiteral("distance"), tr("Distance to the spot (m)"), text(d.distanceM), tr("metres"));
        add(QStringLiteral("per-angle"), tr("Frames per angle"), QString::number(d.perAngle), countHint);
        break;
    }
    }
}

void ParametersModel::add(const QString &key, const QString &label, const QString &value, const QString &hint)
{
    m_fields.push_back({key, label, value, hint});
}

QString ParametersModel::value(const QString &key) const
{
    for (const Field &f : m_fields)
        if (f.key == key)
            return f.value;
    return {};
}

bool ParametersModel::setValue(const QString &key, const QString &value)
{
    for (Field &f : m_fields) {
        if (f.key == key) {
            f.value = value;
            return true;
        }
    }
    return false;
}

bool ParametersModel::applyArguments(const QString &arguments, QString &error)
{
    const QStringList words = arguments.split(QRegularExpression(QStringLiteral("\\s+")), Qt::SkipEmptyParts);
    for (qsizetype i = 0; i < words.size(); ++i) {
        const QString &w = words[i];
        const QString key = w.startsWith(QLatin1String("--")) ? w.mid(2) : QString();
        const bool known = std::any_of(m_fields.begin(), m_fields.end(), [&](const Field &f) { return f.key == key; });
        if (!known || i + 1 >= words.size()) {
            QStringList names;
            for (const Field &f : m_fields)
                names << QStringLiteral("--") + f.key;
            error = tr("\"%1\" is not an option of %2 followed by a value; use %3").arg(w, procedureName(m_kind), names.join(QStringLiteral(", ")));
            return false;
        }
        setValue(key, words[++i]);
    }
    return true;
}

// The core names the CLI option at fault ("--per-node must ..."): the page shows its label.
QString ParametersModel::labelled(const std::string &coreMessage) const
{
    QString m = QString::fromStdString(coreMessage);
    // Longest keys first, so "--to" does not eat part of "--target-distance".
    std::vector<const Field *> byLength;
    for (const Field &f : m_fields)
        byLength.push_back(&f);
    std::sort(byLength.begin(), byLength.end(), [](const Field *a, const Field *b) { return a->key.size() > b->key.size(); });
    for (const Field *f : byLength)
        m.replace(QRegularExpression(QStringLiteral("--%1\\b").arg(QRegularExpression::escape(f->key))), QStringLiteral("\"%1\"").arg(f->label));
    return m;
}

QString ParametersModel::parse(AnyParams &out) const
{
    auto sweep = [this](const QString &key, Sweep &s) -> QString {
        std::string error;
        QString t = value(key).trimmed();
        if (!Sweep::parse(t.toStdString(), "--" + key.toStdString(), s, error))
            return labelled(error);
        return {};
    };
    auto num = [this](const QString &key, double &v) -> QString {
        if (!number(value(key), v))
            return tr("\"%1\" must be a number, not \"%2\"").arg(labelFor(key), value(key));
        return {};
    };
    auto frames = [this](const QString &key, int &v) -> QString {
        if (!count(value(key), v))
            return tr("\"%1\" must be a whole number of frames, not \"%2\"").arg(labelFor(key), value(key));
        return {};
    };
    QString e;
    switch (m_kind) {
    case ProcedureKind::Beam: {
        BeamParams p;
        if (!(e = sweep(QStringLiteral("pan"), p.pan)).isEmpty() || !(e = sweep(QStringLiteral("tilt"), p.tilt)).isEmpty() ||
            !(e = frames(QStringLiteral("per-node"), p.perNode)).isEmpty())
            return e;
        out = p;
        break;
    }
    case ProcedureKind::Range: {
        RangeParams p;
        if (value(QStringLiteral("target-distance")).trimmed().isEmpty())
            return tr("\"%1\" is needed: measure the distance from the sensor to the target along boresight").arg(labelFor(QStringLiteral("target-distance")));
        if (!(e = num(QStringLiteral("target-distance"), p.targetDistanceM)).isEmpty() || !(e = num(QStringLiteral("from"), p.trueRange.from)).isEmpty() ||
            !(e = num(QStringLiteral("to"), p.trueRange.to)).isEmpty() || !(e = num(QStringLiteral("step"), p.trueRange.step)).isEmpty() ||
            !(e = frames(QStringLiteral("per-step"), p.perStep)).isEmpty())
            return e;
        const QString det = value(QStringLiteral("detector")).trimmed().toLower();
        if (det == QLatin1String("max"))
            p.detector = DetectorMode::Max;
        else if (det == QLatin1String("threshold"))
            p.detector = DetectorMode::Threshold;
        else if (det == QLatin1String("cfar"))
            p.detector = DetectorMode::Cfar;
        else
            return tr("\"%1\" must be max, threshold or cfar, not \"%2\"").arg(labelFor(QStringLiteral("detector")), value(QStringLiteral("detector")));
        out = p;
        break;
    }
    case ProcedureKind::Materials: {
        MaterialsParams p;
        for (const QString &n : value(QStringLiteral("samples")).split(QLatin1Char(',')))
            p.samples.push_back(n.trimmed().toStdString());
        if (!(e = frames(QStringLiteral("per-sample"), p.perSample)).isEmpty())
            return e;
        out = p;
        break;
    }
    case ProcedureKind::Visibility: {
        VisibilityParams p;
        p.material = value(QStringLiteral("material")).trimmed().toStdString();
        if (!(e = sweep(QStringLiteral("angles"), p.angles)).isEmpty() || !(e = num(QStringLiteral("distance"), p.distanceM)).isEmpty() ||
            !(e = frames(QStringLiteral("per-angle"), p.perAngle)).isEmpty())
            return e;
        out = p;
        break;
    }
    }
    return {};
}

QString ParametersModel::labelFor(const QString &key) const
{
    for (const Field &f : m_fields)
        if (f.key == key)
            return f.label;
    return key;
}

QString ParametersModel::validate() const
{
    AnyParams p;
    const QString e = parse(p);
    if (!e.isEmpty())
        return e;
    return labelled(std::visit([](const auto &params) { return params.validate(); }, p));
}

AnyParams ParametersModel::params() const
{
    AnyParams p;
    parse(p);
    return p;
}

namespace {
// estimatedSeconds() and stepCount() need a procedure, which needs an instrument it never uses here.
class NoInstrument : public Instrument {
public:
    void begin(const Request &) override {}
    Reply::Status poll(Reply &) override { return Reply::Status::Pending; }
};
} // namespace

std::unique_ptr<Procedure> ParametersModel::makeProcedure(Instrument &instrument) const
{
    struct Make {
        Instrument &i;
        std::unique_ptr<Procedure> operator()(const BeamParams &p) const { return std::make_unique<BeamProcedure>(i, p); }
        std::unique_ptr<Procedure> operator()(const RangeParams &p) const { return std::make_unique<RangeProcedure>(i, p); }
        std::unique_ptr<Procedure> operator()(const MaterialsParams &p) const { return std::make_unique<MaterialsProcedure>(i, p); }
        std::unique_ptr<Procedure> operator()(const VisibilityParams &p) const { return std::make_unique<VisibilityProcedure>(i, p); }
    };
    return std::visit(Make{instrument}, params());
}

int ParametersModel::stepCount() const
{
    if (!validate().isEmpty())
        return 0;
    NoInstrument none;
    return makeProcedure(none)->stepCount();
}

double ParametersModel::estimatedSeconds(double framePeriodS) const
{
    if (!validate().isEmpty())
        return std::numeric_limits<double>::quiet_NaN();
    NoInstrument none;
    return makeProcedure(none)->estimatedSeconds(framePeriodS);
}

QString ParametersModel::formatDuration(double seconds)
{
    if (!std::isfinite(seconds) || seconds < 0)
        return tr("unknown");
    const long s = std::lround(seconds);
    if (s >= 3600)
        return tr("%1 h %2 min").arg(s / 3600).arg((s % 3600) / 60, 2, 10, QLatin1Char('0'));
    if (s >= 60)
        return tr("%1 min %2 s").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'));
    return tr("%1 s").arg(s);
}

} // namespace radar::wizards
