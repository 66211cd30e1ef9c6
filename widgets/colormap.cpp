#include "colormap.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace radar::widgets {
namespace {

struct Stop {
    double t, r, g, b;
};

// Control points sampled from the published maps; linear interpolation between them is
// indistinguishable from the full tables at waterfall sizes.
constexpr Stop kViridis[] = {
    {0.000, 0.267, 0.005, 0.329}, {0.125, 0.283, 0.141, 0.458}, {0.250, 0.254, 0.265, 0.530},
    {0.375, 0.207, 0.372, 0.553}, {0.500, 0.164, 0.471, 0.558}, {0.625, 0.128, 0.567, 0.551},
    {0.750, 0.135, 0.659, 0.518}, {0.875, 0.478, 0.821, 0.318}, {1.000, 0.993, 0.906, 0.144}};

constexpr Stop kTurbo[] = {
    {0.000, 0.190, 0.072, 0.232}, {0.100, 0.276, 0.356, 0.802}, {0.200, 0.231, 0.613, 0.988},
    {0.300, 0.094, 0.837, 0.798}, {0.400, 0.275, 0.973, 0.518}, {0.500, 0.640, 0.990, 0.235},
    {0.600, 0.893, 0.850, 0.219}, {0.700, 0.993, 0.646, 0.190}, {0.800, 0.937, 0.357, 0.070},
    {0.900, 0.765, 0.145, 0.009}, {1.000, 0.480, 0.016, 0.011}};

constexpr Stop kGrey[] = {{0.0, 0.0, 0.0, 0.0}, {1.0, 1.0, 1.0, 1.0}};

template <std::size_t N>
QRgb interpolate(const Stop (&stops)[N], double t)
{
    std::size_t i = 1;
    while (i < N - 1 && stops[i].t < t)
        ++i;
    const Stop &a = stops[i - 1];
    const Stop &b = stops[i];
    const double f = std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0);
    auto channel = [f](double x, double y) { return static_cast<int>(std::lround(255.0 * (x + f * (y - x)))); };
    return qRgb(channel(a.r, b.r), channel(a.g, b.g), channel(a.b, b.b));
}

} // namespace

ColorTable makeColorTable(ColorMapKind kind)
{
    ColorTable table{};
    for (int i = 0; i < 256; ++i) {
        const double t = i / 255.0;
        switch (kind) {
        case ColorMapKind::Viridis: table[i] = interpolate(kViridis, t); break;
        case ColorMapKind::Turbo: table[i] = interpolate(kTurbo, t); break;
        case ColorMapKind::Grey: table[i] = interpolate(kGrey, t); break;
        }
    }
    return table;
}

QStringList colorMapNames()
{
    return {QCoreApplication::translate("radar::widgets::ColorMap", "Viridis"),
            QCoreApplication::translate("radar::widgets::ColorMap", "Turbo"),
            QCoreApplication::translate("radar::widgets::ColorMap", "Grey")};
}

} // namespace radar::widgets
