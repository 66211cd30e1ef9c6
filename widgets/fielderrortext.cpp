#include "fielderrortext.h"

#include <QStringList>

namespace radar::widgets {

QString FieldErrorText::label(const std::string &field, const QString &fallback)
{
    if (field == "slope")
        return tr("SLOPE");
    if (field == "nincr")
        return tr("NINCR");
    if (field == "divider")
        return tr("divider");
    if (field == "padding")
        return tr("padding");
    if (field == "threshold_db")
        return tr("threshold");
    if (field == "guard_cells")
        return tr("guard cells");
    if (field == "training_cells")
        return tr("training cells");
    if (field == "pfa")
        return tr("false-alarm probability");
    if (field == "os_rank")
        return tr("OS-CFAR rank");
    return fallback;
}

QString FieldErrorText::text(const FieldError &e)
{
    QStringList a;
    for (const std::string &arg : e.args)
        a << QString::fromStdString(arg);
    const auto needs = [&](qsizetype n) { return a.size() >= n; };
    const QString english = QString::fromStdString(e.message);
    if (e.rule == "range" && needs(4))
        return tr("%1 %2 is out of range; allowed %3 to %4").arg(label(e.field, a[0]), a[1], a[2], a[3]);
    if (e.rule == "minimum" && needs(2))
        return tr("samples %1 is below the minimum of %2").arg(a[0], a[1]);
    if (e.rule == "positive")
        return tr("bandwidth must be a positive number of Hz");
    if (e.rule == "step_zero" && needs(3))
        return tr("bandwidth %1 Hz with NINCR %2 gives STEP 0; the smallest bandwidth is %3 Hz (NINCR x 6103.515625 Hz, "
                  "STEP 1)")
            .arg(a[0], a[1], a[2]);
    if (e.rule == "band_width" && needs(1))
        return tr("bandwidth %1 Hz exceeds the 250 MHz ISM band (24.000-24.250 GHz)").arg(a[0]);
    if (e.rule == "band" && needs(5))
        return tr("FSTART %1 sweeps %2-%3 GHz, outside the 24.000-24.250 GHz band; allowed FSTART %4 to %5 for this "
                  "bandwidth")
            .arg(a[0], a[1], a[2], a[3], a[4]);
    if (e.rule == "buffer" && needs(6))
        return tr("samples %1 x divider %2 = %3 exceeds the %4-sample capture buffer; allowed at most %5 samples with "
                  "divider %6")
            .arg(a[0], a[1], a[2], a[3], a[4], a[5]);
    if (e.rule == "not_object")
        return tr("a configuration must be a JSON object");
    if (e.rule == "unknown_key" && needs(1))
        return tr("unknown configuration key \"%1\"").arg(a[0]);
    if (e.rule == "type" && needs(3))
        return tr("%1: %2 is not valid; expected %3").arg(a[0], a[1], a[2]);
    return english;
}

QString FieldErrorText::join(const std::vector<FieldError> &errors)
{
    QStringList parts;
    for (const FieldError &e : errors)
        parts << text(e);
    return parts.join(QStringLiteral("; "));
}

} // namespace radar::widgets
