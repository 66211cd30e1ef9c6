#pragma once
// Small pure helpers of the range profile: level at a range between bins, dB and linear, the
// marker difference. Kept apart from the plot so they are tested without pixels.

#include <QString>

#include <cmath>
#include <vector>

namespace radar::widgets {

enum class LevelScale { Db, Linear };

// dBFS to amplitude relative to full scale (a full-scale sine = 1).
inline double dbToLinear(double db) { return std::pow(10.0, db / 20.0); }
inline double linearToDb(double amplitude) { return 20.0 * std::log10(std::max(amplitude, 1e-15)); }
inline double toScale(double db, LevelScale scale) { return scale == LevelScale::Db ? db : dbToLinear(db); }

// Linear interpolation between the bins around rangeM; NaN outside the trace.
double levelAtRange(const std::vector<float> &db, double binM, double rangeM);

struct Marker {
    bool set = false;
    double rangeM = 0;
    double levelDb = 0;
};

// "A 3.200 m -40.1 dB", or the difference "B-A 1.900 m -15.0 dB".
QString markerText(const QString &name, const Marker &m);
QString markerDifferenceText(const Marker &a, const Marker &b);

} // namespace radar::widgets
