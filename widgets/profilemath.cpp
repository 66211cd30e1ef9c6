#include "profilemath.h"

#include <QCoreApplication>

#include <limits>

namespace radar::widgets {

double levelAtRange(const std::vector<float> &db, double binM, double rangeM)
{
    if (db.empty() || binM <= 0 || rangeM < 0)
        return std::numeric_limits<double>::quiet_NaN();
    const double x = rangeM / binM;
    const auto last = static_cast<double>(db.size() - 1);
    if (x > last)
        return std::numeric_limits<double>::quiet_NaN();
    const auto i = static_cast<std::size_t>(std::floor(x));
    if (i + 1 >= db.size())
        return db.back();
    const double f = x - static_cast<double>(i);
    return db[i] + f * (db[i + 1] - db[i]);
}

QString markerText(const QString &name, const Marker &m)
{
    if (!m.set)
        return QCoreApplication::translate("radar::widgets::ProfilePlot", "%1 not set").arg(name);
    return QCoreApplication::translate("radar::widgets::ProfilePlot", "%1 %2 m %3 dB")
        .arg(name)
        .arg(m.rangeM, 0, 'f', 3)
        .arg(m.levelDb, 0, 'f', 1);
}

QString markerDifferenceText(const Marker &a, const Marker &b)
{
    if (!a.set || !b.set)
        return {};
    return QCoreApplication::translate("radar::widgets::ProfilePlot", "B-A %1 m %2 dB")
        .arg(b.rangeM - a.rangeM, 0, 'f', 3)
        .arg(b.levelDb - a.levelDb, 0, 'f', 1);
}

} // namespace radar::widgets
