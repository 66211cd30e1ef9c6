#include "parametermodel.h"

#include "configjson.h"
#include "fielderrortext.h"

#include <nlohmann/json.hpp>

namespace radar::widgets {

ParameterModel::ParameterModel(QObject *parent)
    : QObject(parent)
{
    recompute();
}

void ParameterModel::setConfig(const RadarConfig &config)
{
    m_config = config;
    recompute();
    emit changed();
}

void ParameterModel::edit(const std::function<void(RadarConfig &)> &change)
{
    RadarConfig next = m_config;
    change(next);
    if (next == m_config)
        return;
    m_config = next;
    recompute();
    emit changed();
}

void ParameterModel::setApplied(const RadarConfig &config)
{
    m_applied = config;
    emit changed();
}

void ParameterModel::recompute()
{
    m_errors = validate(m_config);
    // derive() of an invalid configuration is unspecified: keep the last valid numbers.
    if (m_errors.empty())
        m_derived = derive(m_config);
}

QString ParameterModel::errorFor(const QString &field) const
{
    QStringList messages;
    for (const FieldError &e : m_errors)
        if (QString::fromStdString(e.field) == field)
            messages << FieldErrorText::text(e);
    return messages.join(QStringLiteral("; "));
}

QString ParameterModel::allMessages() const
{
    QStringList lines;
    for (const FieldError &e : m_errors)
        lines << FieldErrorText::text(e);
    return lines.join(QLatin1Char('\n'));
}

bool ParameterModel::differsFromDefault(const QString &field) const
{
    static const nlohmann::json defaults = toJson(RadarConfig{});
    const nlohmann::json current = toJson(m_config);
    const std::string key = field.toStdString();
    if (!defaults.contains(key))
        return false;
    return current[key] != defaults[key];
}

QStringList ParameterModel::nonDefaultFields() const
{
    QStringList out;
    for (const QString &f : fieldNames())
        if (differsFromDefault(f))
            out << f;
    return out;
}

QStringList ParameterModel::fieldNames()
{
    return {"pattern", "fstart", "slope", "nincr", "bandwidth_hz", "divider", "samples", "window", "padding",
            "ramps", "detector_mode", "threshold_db", "cfar_kind", "guard_cells", "training_cells", "pfa",
            "os_rank", "band_only"};
}

} // namespace radar::widgets
